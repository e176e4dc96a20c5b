#pragma once
// Matching panel (§3.3, §4.2.2): descriptors, distance, strategy (SPM, FSM), theta per joint
// group (editable, or the detection rates of a fusion run), the gallery frame-sets; runs core's
// matchDataset (pipeline/matching_run.hpp, as `mvreid reid` does) in the background
// (BackgroundJob) over the annotated skeletons or those of any fusion run, then shows the CMC
// curves of the chosen descriptors (integer ranks; enlarge and export from the chart's context
// menu), a Table 4.2-style summary and a ranking browser per query.

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <QImage>
#include <QWidget>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "features/descriptor.hpp"
#include "fusion/fusion_result.hpp"
#include "pipeline/matching_run.hpp"
#include "skeleton/skeleton.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QTableWidget;
class QToolButton;

namespace mvreid {

struct MatchingRunRequest {
  std::vector<DescriptorKind> descriptors;
  std::optional<DistanceKind> distance;  // nullopt: each descriptor's default
  MatchingStrategy strategy = MatchingStrategy::Spm;
  std::array<double, kJointGroupCount> groupTheta = defaultGroupTheta();
  std::string gallery = "0";  // parseGallerySelection syntax
  bool useFusion = false;  // the skeletons of a fusion run instead of the annotated ones
  // With useFusion: signatures from the person, as `mvreid reid --results` samples them
  // (reid/person_sampling.hpp, default options): each joint's part of the 3D body on the
  // foreground against the median background, joints hidden by others left out.
  bool fromThePerson = true;
  // The sampling form's values (the declared options the panel shows: bins, patches, background...).
  OptionValues sampling;
};

inline constexpr int kRankingTopK = 5;  // gallery identities shown per query

struct MatchingMethodResult {
  QString name;  // e.g. "hist-hsv / correlation / spm"
  ReidEvaluation evaluation;
  // Per query (evaluation.queries order), the per-joint split of its top-k distances.
  std::vector<std::vector<DistanceBreakdown>> breakdowns;
};

struct MatchingRunOutput {
  std::vector<MatchingMethodResult> methods;
  // Per observation (the order ReidQueryResult::observation and galleryObservations index),
  // the person's crop in each of its views.
  std::vector<std::vector<QImage>> crops;
  QString error;
};

// The person's box in one view (the valid joints' bounds, padded), cut out and scaled to
// `height` pixels; null if no joint is valid.
// `described` (8-bit, image size, may be empty): the pixels the signature sees; the rest is dimmed.
QImage personCrop(const cv::Mat& image, const Skeleton2D& skeleton, int height = 96, const cv::Mat& described = {});

// The options of core's matching run (pipeline/matching_run.hpp) the panel's request stands for.
MatchingRunOptions matchingRunOptions(const MatchingRunRequest& request);

// The work of one run, callable without GUI: core's matchDataset, with the crops the browser
// shows. Throws what matchDataset throws (Error naming the option, Cancelled).
MatchingRunOutput runMatching(const Dataset& dataset, const Annotations& annotations, const FusionResults* fusion,
                              const MatchingRunRequest& request, const Progress& progress = {});

class ChartView;
class FusionRuns;

class MatchingPanel : public QWidget {
  Q_OBJECT
public:
  explicit MatchingPanel(QWidget* parent = nullptr);
  ~MatchingPanel() override;

  void setDataset(const Dataset* dataset, const Annotations* annotations);
  // The fusion runs whose skeletons can be matched (owned by the main window).
  void setRuns(FusionRuns* runs);
  // Matches the skeletons of fusion run `index` (-1: the annotated skeletons).
  void setSkeletonSource(int run);
  int skeletonSource() const;

  MatchingRunRequest request() const;
  void setDescriptors(const std::vector<DescriptorKind>& kinds);
  void start();
  bool running() const;
  void waitForRun();

  const std::optional<MatchingRunOutput>& output() const { return output_; }
  ChartView* chart() const { return chart_; }
  QTableWidget* summary() const { return summary_; }
  QTableWidget* rankings() const { return rankings_; }
  class RankingBrowser* rankingBrowser() const { return browser_; }
  // Persons x frame-sets, checked = that frame-set supplies the person's gallery model.
  QTableWidget* galleryPicker() const { return galleryTable_; }
  QToolButton* leaveOneOutButton() const { return leaveOneOut_; }
  void setGallery(const QString& text);
  // Shows query `row` of the current method in the ranking browser.
  void showQuery(int row);

signals:
  void finished();
  void frameSetActivated(int index);

private:
  void loadSettings();
  void saveSettings() const;
  void showOutput();
  void showRankings(int method);
  void galleryFromPicker();
  void pickerFromGallery();
  void fillSources();

  const Dataset* dataset_ = nullptr;
  const Annotations* annotations_ = nullptr;
  FusionRuns* runs_ = nullptr;
  QListWidget* descriptors_;
  QComboBox* distance_;
  QComboBox* strategy_;
  QComboBox* source_;
  QLineEdit* gallery_;
  QTableWidget* theta_;
  QPushButton* thetaFromRates_;
  QCheckBox* fromThePerson_;
  class OptionForm* samplingForm_;
  QPushButton* run_;
  QLabel* status_;
  ChartView* chart_;
  QTableWidget* summary_;
  QComboBox* rankingMethod_;
  QTableWidget* rankings_;
  QTableWidget* galleryTable_;
  QToolButton* pickGallery_;
  QToolButton* leaveOneOut_;
  QString fixedGallery_;  // the frame-sets typed before leave-one-out was switched on
  class RankingBrowser* browser_;
  class BackgroundJob* job_;
  std::optional<MatchingRunOutput> output_;
};

}  // namespace mvreid
