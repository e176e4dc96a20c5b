#pragma once
// Two fusion runs side by side (any pair of the Runs list: PBD vs MRE, MRE vs MRE+flip, two
// detectors): per frame-set a table of what each run found (people, reprojection error, the
// people both runs found and how far apart they put them) and, given annotations, each run's
// pose error and the change; a chart over the frame-sets and, given annotations, the per-picture
// chart of the thesis' Figs. 4.3/4.4 for the pair. Rows and points jump to their frame-set.

#include <optional>

#include <QWidget>

#include "dataset/annotations.hpp"
#include "evaluation/fusion_comparison.hpp"

class QComboBox;
class QLabel;
class QTableWidget;
class QTabWidget;

namespace mvreid {

class ChartView;
class FusionRuns;

class RunComparisonPanel : public QWidget {
  Q_OBJECT
public:
  explicit RunComparisonPanel(FusionRuns* runs, QWidget* parent = nullptr);

  // The ground truth the pose errors are measured against (null: none).
  void setAnnotations(const Annotations* truth);
  // Compares runs `first` (A) and `second` (B) of the list.
  void compare(int first, int second);
  void refresh();

  const std::optional<FusionComparison>& comparison() const { return comparison_; }
  QTableWidget* table() const { return table_; }
  ChartView* frameSetChart() const { return frameSetChart_; }
  ChartView* pictureChart() const { return pictureChart_; }
  QTabWidget* charts() const { return charts_; }
  QLabel* summary() const { return summary_; }
  bool exportCsv(const QString& path, QString* error = nullptr) const;

signals:
  void frameSetActivated(int index);

private:
  void fillChoices();

  FusionRuns* runs_;
  const Annotations* truth_ = nullptr;
  QComboBox* first_;
  QComboBox* second_;
  QLabel* summary_;
  QTableWidget* table_;
  QTabWidget* charts_;
  ChartView* frameSetChart_;
  ChartView* pictureChart_;
  std::optional<FusionComparison> comparison_;
  QString pathFirst_, pathSecond_;  // the pair shown, kept while the list changes
};

}  // namespace mvreid
