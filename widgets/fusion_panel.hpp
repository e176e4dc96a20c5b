#pragma once
// Fusion panel: every option of a fusion run (method, detector, tracking: their one declaration,
// pipeline/fusion_run_options.hpp, as an OptionForm);
// runs on the selected frame-sets in the background with progress and cancel, saving the run in
// the dataset's runs/ folder (or a folder the user chooses) as it goes. It shows the current
// run (FusionRuns): a summary of what is known without ground truth (people, statures, floor,
// implausible people, reprojection error), per frame-set a table with, given annotations, the
// single-camera best detection's and the fused pose error, and a chart of the per-picture
// errors over the frame-sets; clicking a row or a point jumps to that frame-set. The settings
// are kept between sessions.

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <QWidget>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "evaluation/pose_evaluation.hpp"
#include "fusion/fusion_result.hpp"
#include "pipeline/fusion_run.hpp"
#include "util/progress.hpp"

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QToolButton;

namespace mvreid {

class ChartView;
class OptionForm;
class FusionRuns;
struct FusionRunEntry;

struct FusionRunOutput {
  FusionResults results;
  PoseEvaluationReport report;  // against the annotations the run was given (empty without)
  QString path;                 // where the run was saved
  QString error;                // non-empty when the run failed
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

  // The runs the panel adds to and shows the current one of (owned by the main window).
  void setRuns(FusionRuns* runs);
  void setDataset(const Dataset* dataset, const Annotations* truth);
  // Which frame-sets a run covers (the browser's selection).
  void setSelectionProvider(std::function<std::vector<int>()> provider) { selection_ = std::move(provider); }

  // The run the panel's settings ask for: core's options, as `mvreid fuse` builds them (without
  // an output file: start() names one).
  FusionRunOptions runOptions() const;
  void setMethod(FusionMethod method);
  // Where runs are saved; empty: the dataset's runs/ folder.
  void setRunsFolder(const QString& folder);
  QString runsFolder() const;
  void start();
  void cancel();
  bool running() const;
  // Waits for a started run to finish and its results to be shown (tests, screenshots).
  void waitForRun();

  // The last run started here (also in FusionRuns unless it failed).
  const std::optional<FusionRunOutput>& output() const { return output_; }
  QTableWidget* table() const { return table_; }
  ChartView* chart() const { return chart_; }
  QLabel* summary() const { return summary_; }
  // Shows or hides the settings form (the results then take the whole panel).
  void setSettingsVisible(bool on);

  // Re-evaluates the current run (the annotations changed).
  void refresh();

signals:
  void frameSetActivated(int index);
  void finished();

private:
  void runFinished();
  void showRun(const FusionRunEntry* run);
  void loadSettings();
  void saveSettings() const;
  void setStatus(const QString& text);

  const Dataset* dataset_ = nullptr;
  const Annotations* truth_ = nullptr;
  FusionRuns* runs_ = nullptr;
  std::function<std::vector<int>()> selection_;
  OptionForm* options_;  // the run's options, from their declaration
  QLineEdit* runsFolder_;
  QToolButton* settingsButton_;
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  QLabel* summary_;
  QTableWidget* table_;
  ChartView* chart_;
  class BackgroundJob* job_;  // the run
  std::optional<FusionRunOutput> output_;
  std::size_t started_ = 0;  // frame-sets the running run was asked for
  bool settingsChosen_ = false;  // the user showed or hid the settings
};

}  // namespace mvreid
