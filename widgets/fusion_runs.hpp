#pragma once
// The fusion runs open in the studio: every run of the fusion panel (saved in the dataset's
// runs/ folder as it goes), the runs/ files found when a dataset opens, and results files
// opened from elsewhere (File > Open results, --results). One of them is the current run: the
// views' overlays, the 3D scene, the fusion panel's table and chart all show it, and only it.
// The comparison and matching panels pick any of them.

#include <memory>
#include <optional>
#include <vector>

#include <QObject>
#include <QString>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "evaluation/pose_evaluation.hpp"
#include "fusion/fusion_result.hpp"
#include "fusion/fusion_summary.hpp"

namespace mvreid {

struct FusionRunEntry {
  QString path;            // its results file
  FusionResults results;
  FusionResultsSummary summary;  // what is known without ground truth
  QString description;     // method, detector and options (describeFusionRun)
  bool cancelled = false;  // stopped by the user in this session (the file holds what finished)
};

class FusionRuns : public QObject {
  Q_OBJECT
public:
  explicit FusionRuns(QObject* parent = nullptr);

  // Forgets every run, then lists the dataset's runs/ folder (unreadable or foreign files are
  // skipped and named in `skipped`). The current run becomes the newest complete one.
  void setDataset(const Dataset* dataset, QStringList* skipped = nullptr);
  const Dataset* dataset() const { return dataset_; }

  // Loads a results file and makes it current; a file already open only becomes current.
  // Refuses (false, the reason in `error`) a file that cannot be read or that belongs to
  // another recording, with checkFusionResultsMatchDataset's message.
  bool open(const QString& path, QString* error = nullptr);
  // A run of this session, already written to `path`; `makeCurrent` false keeps the current
  // run (a cancelled run is listed, not shown).
  int add(const QString& path, FusionResults results, bool cancelled, bool makeCurrent);
  // Writes run `index` to `path` atomically; the run is then that file.
  bool saveAs(int index, const QString& path, QString* error = nullptr);
  // Forgets run `index` (its file stays).
  void remove(int index);

  int count() const { return static_cast<int>(runs_.size()); }
  const FusionRunEntry& at(int index) const { return *runs_[static_cast<std::size_t>(index)]; }
  int indexOf(const QString& path) const;
  int current() const { return current_; }
  const FusionRunEntry* currentRun() const { return current_ >= 0 ? &at(current_) : nullptr; }
  void setCurrent(int index);

  // Its evaluation against `truth` (the annotations): nullopt when no fused person matches.
  static std::optional<PoseEvaluationReport> evaluate(const FusionResults& results, const Annotations& truth);

signals:
  void listChanged();
  void currentChanged(int index);

private:
  static QString canonical(const QString& path);
  void show(int index);  // current, and announced even when it already was

  const Dataset* dataset_ = nullptr;
  std::vector<std::shared_ptr<FusionRunEntry>> runs_;
  int current_ = -1;
};

}  // namespace mvreid
