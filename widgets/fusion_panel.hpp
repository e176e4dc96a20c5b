#pragma once
// Fusion panel: method (best, centroid, MRE with k, flip-aware, robust, robust joints) and
// detector (PBD with a model and its detection options, simulated from the annotations, or a
// source of imported detections);
// runs on the selected frame-sets in the background with progress and cancel, then shows per
// frame-set the single-camera best detection error, the fused error and MRE's reprojection
// error against the annotations, as a table and as a chart over pictures (Figs. 4.3/4.4).
// Selecting a row jumps to that frame-set.

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <QFutureWatcher>
#include <QWidget>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "eval/pose_evaluation.hpp"
#include "fusion/fusion_result.hpp"
#include "pipeline/fusion_run.hpp"
#include "util/progress.hpp"

class QCheckBox;
class QDoubleSpinBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
namespace QtCharts {}
class QChartView;

namespace mvreid {

struct FusionRunOutput {
  FusionResults results;
  PoseEvaluationReport report;
  QString error;  // non-empty when the run failed
  bool cancelled = false;
};

// The work of one run: fuseDataset (core/pipeline, the run of `mvreid fuse`) on the panel's
// annotations, then the evaluation of `mvreid eval-pose`; callable without GUI.
FusionRunOutput runFusion(const Dataset& dataset, const Annotations& truth, const FusionRunOptions& options,
                          const Progress& progress);

class FusionPanel : public QWidget {
  Q_OBJECT
public:
  explicit FusionPanel(QWidget* parent = nullptr);
  ~FusionPanel() override;

  void setDataset(const Dataset* dataset, const Annotations* truth);
  // Which frame-sets a run covers (the browser's selection).
  void setSelectionProvider(std::function<std::vector<int>()> provider) { selection_ = std::move(provider); }

  // The run the panel's settings ask for: core's options, as `mvreid fuse` builds them.
  FusionRunOptions runOptions() const;
  void setMethod(FusionMethod method);
  void start();
  void cancel();
  bool running() const { return watcher_.isRunning(); }
  // Waits for a started run to finish and its results to be shown (tests, screenshots).
  void waitForRun();

  const std::optional<FusionRunOutput>& output() const { return output_; }
  QTableWidget* table() const { return table_; }
  QChartView* chart() const { return chart_; }

signals:
  void frameSetActivated(int index);
  void finished();

private:
  void showOutput();

  const Dataset* dataset_ = nullptr;
  const Annotations* truth_ = nullptr;
  std::function<std::vector<int>()> selection_;
  QComboBox* method_;
  QSpinBox* k_;
  QCheckBox* flip_;
  QCheckBox* robust_;
  QCheckBox* robustJoints_;
  QComboBox* detector_;
  QLineEdit* model_;
  QSpinBox* detectWidth_;
  QSpinBox* detectHeight_;
  QDoubleSpinBox* nms_;
  QSpinBox* pbdCandidates_;
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* summary_;
  QTableWidget* table_;
  QChartView* chart_;
  std::shared_ptr<std::atomic<bool>> cancelFlag_;
  QFutureWatcher<FusionRunOutput> watcher_;
  std::optional<FusionRunOutput> output_;
};

}  // namespace mvreid
