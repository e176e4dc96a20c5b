#include "matching_panel.hpp"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <QScrollArea>
#include <QToolButton>
#include <opencv2/imgproc.hpp>

#include "evaluation/fusion_evaluation.hpp"
#include "widgets/adaptive_splitter.hpp"
#include "widgets/background_job.hpp"
#include "widgets/chart_view.hpp"
#include "widgets/option_form.hpp"
#include "widgets/fusion_runs.hpp"
#include "widgets/ranking_browser.hpp"

namespace mvreid {

namespace {
constexpr const char* kSettingsGroup = "matching";
}  // namespace

QImage personCrop(const cv::Mat& image, const Skeleton2D& skeleton, int height, const cv::Mat& described) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int j = 0; j < kJointCount; ++j) {
    if (!skeleton.valid[static_cast<std::size_t>(j)]) continue;
    const auto& q = skeleton.joints[static_cast<std::size_t>(j)];
    x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x()), y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
  }
  if (image.empty() || x0 > x1 || height <= 0) return {};
  // The joints span from the head's centre to the ankles: pad for the head top, the feet and the arms.
  const double h = std::max(y1 - y0, 8.0);
  const double cx = (x0 + x1) / 2, half = std::max((x1 - x0) / 2 + 0.1 * h, 0.22 * h);
  const cv::Rect box = cv::Rect(cv::Point(static_cast<int>(std::floor(cx - half)), static_cast<int>(std::floor(y0 - 0.15 * h))),
                                cv::Point(static_cast<int>(std::ceil(cx + half)), static_cast<int>(std::ceil(y1 + 0.08 * h)))) &
                       cv::Rect(0, 0, image.cols, image.rows);
  if (box.width < 2 || box.height < 2) return {};
  cv::Mat scaled, crop = image(box);
  if (!described.empty() && described.size() == image.size()) {
    crop = crop / 3;
    image(box).copyTo(crop, described(box));
  }
  const double f = double(height) / box.height;
  cv::resize(crop, scaled, cv::Size(std::max(1, static_cast<int>(std::lround(box.width * f))), height), 0, 0,
             f < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  if (scaled.type() != CV_8UC3) return {};
  return QImage(scaled.data, scaled.cols, scaled.rows, static_cast<qsizetype>(scaled.step), QImage::Format_BGR888).copy();
}

MatchingRunOptions matchingRunOptions(const MatchingRunRequest& r) {
  MatchingRunOptions o;
  matchingRunOptionSet().apply(o, r.sampling);
  o.descriptors = r.descriptors;
  o.distance = r.distance;
  o.strategy = r.strategy;
  o.gallery = r.gallery;
  QStringList theta;
  for (double t : r.groupTheta) theta << QString::number(t, 'g', 17);
  o.theta = theta.join(',').toStdString();
  if (!r.fromThePerson) {
    // The method's squares at the reprojected joints, as on the annotated skeletons.
    o.sampling.placement = PatchPlacement::JointSquares;
    o.sampling.background = BackgroundSource::None;
    o.sampling.leaveOutOccluded = false;
  }
  o.breakdowns = kRankingTopK;
  return o;
}

MatchingRunOutput runMatching(const Dataset& dataset, const Annotations& annotations, const FusionResults* fusion,
                              const MatchingRunRequest& request, const Progress& progress) {
  MatchingSource source;
  source.dataset = &dataset;
  source.annotations = &annotations;
  source.annotationsFile = (dataset.folder / kAnnotationsFileName).string();
  if (request.useFusion) source.fused = fusion;
  const MatchingRun run = matchDataset(source, matchingRunOptions(request), progress);
  MatchingRunOutput out;
  out.crops.reserve(run.observations.size());
  for (const PersonObservation& o : run.observations) {
    std::vector<QImage> views;
    // Sampled from the person: what the signature sees at full brightness, the rest dimmed.
    for (const PersonView& v : o.views) views.push_back(personCrop(v.image, v.skeleton, 96, v.keypoints ? describedPixels(v) : cv::Mat()));
    out.crops.push_back(std::move(views));
  }
  for (const MatchingMethodRun& m : run.methods)
    out.methods.push_back({QStringLiteral("%1 / %2 / %3")
                               .arg(QString::fromUtf8(descriptorName(m.method.descriptor).data()),
                                    QString::fromUtf8(distanceName(m.method.distance).data()),
                                    QString::fromUtf8(strategyName(m.method.strategy).data())),
                           m.evaluation, m.breakdowns});
  return out;
}

MatchingPanel::MatchingPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* top = new QVBoxLayout();
  auto* form = new QFormLayout();
  descriptors_ = new QListWidget(this);
  for (DescriptorKind k : allDescriptors()) {
    auto* item = new QListWidgetItem(QString::fromUtf8(descriptorName(k).data()), descriptors_);
    item->setData(Qt::UserRole, static_cast<int>(k));
    item->setCheckState(k == DescriptorKind::HistHsv || k == DescriptorKind::HistRgb ? Qt::Checked : Qt::Unchecked);
  }
  descriptors_->setMaximumHeight(120);
  distance_ = new QComboBox(this);
  distance_->setObjectName(QStringLiteral("distance"));
  distance_->addItem(tr("Descriptor default"), -1);
  for (DistanceKind d : allDistances()) distance_->addItem(QString::fromUtf8(distanceName(d).data()), static_cast<int>(d));
  strategy_ = new QComboBox(this);
  strategy_->setObjectName(QStringLiteral("strategy"));
  strategy_->addItem(tr("Skeleton parts matching (SPM)"), static_cast<int>(MatchingStrategy::Spm));
  strategy_->addItem(tr("Full skeleton matching (FSM)"), static_cast<int>(MatchingStrategy::Fsm));
  strategy_->addItem(tr("FSM, same camera"), static_cast<int>(MatchingStrategy::FsmSameCamera));
  source_ = new QComboBox(this);
  source_->setObjectName(QStringLiteral("skeletonSource"));
  source_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  source_->setMinimumContentsLength(16);
  source_->setToolTip(tr("The skeletons whose joints the descriptors are taken at: the annotated ones or a fusion run's"));
  source_->addItem(tr("Annotated skeletons"), -1);
  connect(source_, &QComboBox::currentIndexChanged, this, [this] {
    thetaFromRates_->setEnabled(skeletonSource() >= 0);
    fromThePerson_->setEnabled(skeletonSource() >= 0);
  });
  fromThePerson_ = new QCheckBox(tr("Patches from the person"), this);
  fromThePerson_->setObjectName(QStringLiteral("fromThePerson"));
  fromThePerson_->setToolTip(tr("Each joint's part of the 3D body, on the foreground against the median background; joints hidden by others left out"));
  fromThePerson_->setChecked(MatchingRunRequest{}.fromThePerson);
  fromThePerson_->setEnabled(false);
  gallery_ = new QLineEdit(QStringLiteral("0"), this);
  gallery_->setObjectName("gallery");
  gallery_->setToolTip(tr("Gallery frame-sets, e.g. 0 or 0-2,5, per person p1=0;p2=3, or leave-one-out"));
  connect(gallery_, &QLineEdit::editingFinished, this, &MatchingPanel::pickerFromGallery);
  leaveOneOut_ = new QToolButton(this);
  leaveOneOut_->setObjectName(QStringLiteral("leaveOneOut"));
  leaveOneOut_->setText(tr("Leave one out"));
  leaveOneOut_->setToolTip(tr("Each frame-set in turn gives the queries, all the others the gallery"));
  leaveOneOut_->setCheckable(true);
  pickGallery_ = new QToolButton(this);
  pickGallery_->setText(tr("Per person..."));
  pickGallery_->setToolTip(tr("Pick the model frame-sets of each person"));
  pickGallery_->setCheckable(true);
  pickGallery_->setChecked(true);
  auto* galleryRow = new QHBoxLayout();
  galleryRow->addWidget(gallery_, 1);
  galleryRow->addWidget(leaveOneOut_);
  galleryRow->addWidget(pickGallery_);
  form->addRow(tr("Descriptors"), descriptors_);
  form->addRow(tr("Distance"), distance_);
  form->addRow(tr("Strategy"), strategy_);
  form->addRow(tr("Skeletons"), source_);
  form->addRow(QString(), fromThePerson_);
  form->addRow(tr("Gallery"), galleryRow);
  top->addLayout(form);
  // The declared options the panel has no editor of its own for (pipeline/matching_run_options.hpp),
  // folded away until asked for.
  auto* samplingToggle = new QToolButton(this);
  samplingToggle->setObjectName(QStringLiteral("samplingToggle"));
  samplingToggle->setText(tr("Sampling options"));
  samplingToggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  samplingToggle->setArrowType(Qt::RightArrow);
  samplingToggle->setCheckable(true);
  samplingToggle->setAutoRaise(true);
  samplingForm_ = new OptionForm(matchingRunOptionSet().infos(), matchingRunOptionSet().values(MatchingRunOptions{}), this);
  samplingForm_->setObjectName(QStringLiteral("samplingOptions"));
  samplingForm_->setVisible(false);
  connect(samplingToggle, &QToolButton::toggled, this, [this, samplingToggle](bool open) {
    samplingToggle->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
    samplingForm_->setVisible(open);
  });
  top->addWidget(samplingToggle);
  top->addWidget(samplingForm_);

  galleryTable_ = new QTableWidget(this);
  galleryTable_->setObjectName("galleryPicker");
  galleryTable_->setToolTip(tr("Checked: that frame-set supplies the person's gallery model"));
  galleryTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  galleryTable_->horizontalHeader()->setDefaultSectionSize(34);
  galleryTable_->setMinimumHeight(130);
  connect(galleryTable_, &QTableWidget::itemChanged, this, &MatchingPanel::galleryFromPicker);
  connect(pickGallery_, &QToolButton::toggled, galleryTable_, &QWidget::setVisible);
  connect(leaveOneOut_, &QToolButton::toggled, this, [this](bool on) {
    // The frame-sets typed before stay for when leave-one-out is switched off again.
    if (on == (gallery_->text() == QLatin1String(kLeaveOneOutGallery))) return;
    if (on) fixedGallery_ = gallery_->text();
    setGallery(on ? QString::fromLatin1(kLeaveOneOutGallery) : (fixedGallery_.isEmpty() ? QStringLiteral("0") : fixedGallery_));
  });
  top->addWidget(galleryTable_);

  auto* thetaBox = new QVBoxLayout();
  theta_ = new QTableWidget(kJointGroupCount, 1, this);
  theta_->setHorizontalHeaderLabels({tr("Theta")});
  const QStringList groups{tr("Head"), tr("Upper torso"), tr("Arms"), tr("Hands"), tr("Lower torso"), tr("Legs"), tr("Feet")};
  theta_->setVerticalHeaderLabels(groups);
  for (int g = 0; g < kJointGroupCount; ++g) {
    theta_->setItem(g, 0, new QTableWidgetItem(QString::number(defaultGroupTheta()[static_cast<std::size_t>(g)], 'f', 2)));
  }
  theta_->horizontalHeader()->setStretchLastSection(true);
  theta_->verticalHeader()->setDefaultSectionSize(24);
  theta_->setMinimumHeight(kJointGroupCount * 24 + 30);
  thetaFromRates_ = new QPushButton(tr("From detection rates"), this);
  thetaFromRates_->setToolTip(tr("Theta = the chosen run's detection rate per joint group against the annotations (Table 4.1)"));
  thetaFromRates_->setEnabled(false);
  connect(thetaFromRates_, &QPushButton::clicked, this, [this] {
    const int run = skeletonSource();
    if (!runs_ || run < 0 || !annotations_) return;
    const FusionResults& results = runs_->at(run).results;
    const auto report = FusionRuns::evaluate(results, *annotations_);
    const SeriesSummary* s = report ? report->find(fusionSeriesName(results)) : nullptr;
    if (!s) {
      status_->setText(tr("No annotated person matches that run's people: no detection rates."));
      return;
    }
    for (int g = 0; g < kJointGroupCount; ++g) theta_->item(g, 0)->setText(QString::number(s->theta[static_cast<std::size_t>(g)], 'f', 2));
  });
  thetaBox->addWidget(theta_);
  thetaBox->addWidget(thetaFromRates_);
  top->addLayout(thetaBox);
  auto* settings = new QWidget(this);
  auto* settingsLayout = new QVBoxLayout(settings);
  settingsLayout->setContentsMargins(0, 0, 0, 0);

  auto* buttons = new QHBoxLayout();
  run_ = new QPushButton(tr("Run matching"), this);
  status_ = new QLabel(this);
  buttons->addWidget(run_);
  buttons->addWidget(status_, 1);
  settingsLayout->addLayout(buttons);
  settingsLayout->addLayout(top);
  settingsLayout->addStretch(1);
  auto* settingsScroll = new QScrollArea(this);
  settingsScroll->setWidget(settings);
  settingsScroll->setWidgetResizable(true);
  settingsScroll->setFrameShape(QFrame::NoFrame);
  settingsScroll->setMinimumHeight(80);

  auto* split = new AdaptiveSplitter(this, 1.6);
  chart_ = new ChartView(this);
  chart_->setObjectName("cmcChart");
  summary_ = new QTableWidget(this);
  summary_->setColumnCount(5);
  summary_->setHorizontalHeaderLabels({tr("Method"), tr("Rank-1 (%)"), tr("nAUC (%)"), tr("mAP (%)"), tr("Queries")});
  summary_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  // Narrow (the panel in its column): the method's name wraps, whole in its tooltip.
  summary_->setWordWrap(true);
  summary_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  summary_->verticalHeader()->hide();
  summary_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  auto* rankBox = new QWidget(this);
  auto* rl = new QVBoxLayout(rankBox);
  rl->setContentsMargins(0, 0, 0, 0);
  rankingMethod_ = new QComboBox(rankBox);
  rankings_ = new QTableWidget(rankBox);
  rankings_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  rankings_->setSelectionBehavior(QAbstractItemView::SelectRows);
  rankings_->setSelectionMode(QAbstractItemView::SingleSelection);
  rankings_->verticalHeader()->hide();
  browser_ = new RankingBrowser(rankBox);
  auto* browserScroll = new QScrollArea(rankBox);
  browserScroll->setWidget(browser_);
  browserScroll->setWidgetResizable(false);
  browserScroll->setMinimumHeight(120);
  auto* rankSplit = new AdaptiveSplitter(rankBox, 1.4);
  rankSplit->addWidget(rankings_);
  rankSplit->addWidget(browserScroll);
  rankSplit->setWeights({1, 2});
  rl->addWidget(rankingMethod_);
  rl->addWidget(rankSplit, 1);
  connect(rankings_, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) { showQuery(row); });
  connect(rankingMethod_, &QComboBox::currentIndexChanged, this, &MatchingPanel::showRankings);
  connect(rankings_, &QTableWidget::cellClicked, this, [this](int row, int) {
    emit frameSetActivated(rankings_->item(row, 0)->data(Qt::UserRole).toInt());
  });
  split->addWidget(chart_);
  split->addWidget(summary_);
  split->setWeights({3, 2});
  // Settings on the left (scrolling); on the right the curves and the summary above the rankings.
  auto* results = new QSplitter(Qt::Vertical, this);
  results->addWidget(split);
  results->addWidget(rankBox);
  results->setStretchFactor(0, 3);
  results->setStretchFactor(1, 2);
  auto* outer = new AdaptiveSplitter(this, 1.4);
  outer->addWidget(settingsScroll);
  outer->addWidget(results);
  outer->setWeights({1, 3});
  layout->addWidget(outer, 1);

  connect(run_, &QPushButton::clicked, this, &MatchingPanel::start);
  job_ = new BackgroundJob(this);
  connect(job_, &BackgroundJob::progressed, this, [this](qint64 done, qint64 total, const QString& label) {
    status_->setText(tr("Matching: %1 (%2/%3)").arg(label).arg(done).arg(total));
  });
  loadSettings();
}

MatchingPanel::~MatchingPanel() { saveSettings(); }

bool MatchingPanel::running() const { return job_->running(); }

// What the user chose to match with, kept between sessions; the gallery names a recording's
// frame-sets and persons, so only leave-one-out (which fits any recording) is kept of it.
void MatchingPanel::loadSettings() {
  QSettings s;
  s.beginGroup(kSettingsGroup);
  if (s.contains("descriptors")) {
    const QStringList names = s.value("descriptors").toStringList();
    for (int i = 0; i < descriptors_->count(); ++i)
      descriptors_->item(i)->setCheckState(names.contains(descriptors_->item(i)->text()) ? Qt::Checked : Qt::Unchecked);
  }
  distance_->setCurrentIndex(std::max(0, distance_->findData(s.value("distance", -1).toInt())));
  strategy_->setCurrentIndex(std::max(0, strategy_->findData(s.value("strategy", strategy_->currentData()).toInt())));
  fromThePerson_->setChecked(s.value("from_the_person", fromThePerson_->isChecked()).toBool());
  leaveOneOut_->setChecked(s.value("leave_one_out", false).toBool());
  const QStringList theta = s.value("theta").toStringList();
  if (theta.size() == kJointGroupCount)
    for (int g = 0; g < kJointGroupCount; ++g) {
      bool ok = false;
      const double value = theta[g].toDouble(&ok);
      if (ok && value >= 0.0) theta_->item(g, 0)->setText(QString::number(value, 'f', 2));
    }
  s.beginGroup("sampling");
  samplingForm_->load(s);
}

void MatchingPanel::saveSettings() const {
  QSettings s;
  s.beginGroup(kSettingsGroup);
  QStringList names;
  for (int i = 0; i < descriptors_->count(); ++i)
    if (descriptors_->item(i)->checkState() == Qt::Checked) names << descriptors_->item(i)->text();
  s.setValue("descriptors", names);
  s.setValue("distance", distance_->currentData());
  s.setValue("strategy", strategy_->currentData());
  s.setValue("from_the_person", fromThePerson_->isChecked());
  s.setValue("leave_one_out", leaveOneOut_->isChecked());
  QStringList theta;
  for (int g = 0; g < kJointGroupCount; ++g) theta << theta_->item(g, 0)->text();
  s.setValue("theta", theta);
  s.beginGroup("sampling");
  samplingForm_->save(s);
}

void MatchingPanel::setDataset(const Dataset* dataset, const Annotations* annotations) {
  job_->abandon();  // a run of the dataset before
  run_->setEnabled(true);
  dataset_ = dataset;
  annotations_ = annotations;
  output_.reset();
  summary_->setRowCount(0);
  rankings_->setRowCount(0);
  rankingMethod_->clear();
  browser_->setQuery(std::nullopt);
  {
    QSignalBlocker block(galleryTable_);
    galleryTable_->clear();
    const int persons = dataset_ ? static_cast<int>(dataset_->persons.size()) : 0;
    const int framesets = dataset_ ? static_cast<int>(dataset_->framesets.size()) : 0;
    galleryTable_->setRowCount(persons);
    galleryTable_->setColumnCount(framesets);
    QStringList rows, cols;
    for (int r = 0; r < persons; ++r) rows << QString::fromStdString(dataset_->persons[static_cast<std::size_t>(r)].id);
    for (int c = 0; c < framesets; ++c) cols << QString::number(dataset_->framesets[static_cast<std::size_t>(c)].index);
    galleryTable_->setVerticalHeaderLabels(rows);
    galleryTable_->setHorizontalHeaderLabels(cols);
    for (int r = 0; r < persons; ++r)
      for (int c = 0; c < framesets; ++c) {
        auto* item = new QTableWidgetItem();
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
        item->setCheckState(Qt::Unchecked);
        galleryTable_->setItem(r, c, item);
      }
  }
  pickerFromGallery();
  chart_->setData({});
}

void MatchingPanel::setRuns(FusionRuns* runs) {
  if (runs_) disconnect(runs_, nullptr, this, nullptr);
  runs_ = runs;
  if (runs_) {
    connect(runs_, &FusionRuns::listChanged, this, &MatchingPanel::fillSources);
    // A run just made current is the one to match, unless the user chose otherwise.
    connect(runs_, &FusionRuns::currentChanged, this, [this](int run) {
      if (skeletonSource() >= 0 && run >= 0) setSkeletonSource(run);
    });
  }
  fillSources();
}

void MatchingPanel::fillSources() {
  const QString chosen = skeletonSource() >= 0 && runs_ && skeletonSource() < runs_->count() ? runs_->at(skeletonSource()).path : QString();
  QSignalBlocker block(source_);
  source_->clear();
  source_->addItem(tr("Annotated skeletons"), -1);
  for (int i = 0; runs_ && i < runs_->count(); ++i)
    source_->addItem(tr("Fused: %1").arg(runs_->at(i).description), i);
  const int keep = runs_ && !chosen.isEmpty() ? runs_->indexOf(chosen) : -1;
  source_->setCurrentIndex(keep + 1);
  thetaFromRates_->setEnabled(skeletonSource() >= 0);
  fromThePerson_->setEnabled(skeletonSource() >= 0);
}

void MatchingPanel::setSkeletonSource(int run) {
  const int i = source_->findData(run);
  source_->setCurrentIndex(i >= 0 ? i : 0);
}

int MatchingPanel::skeletonSource() const { return source_->currentIndex() >= 0 ? source_->currentData().toInt() : -1; }

void MatchingPanel::setDescriptors(const std::vector<DescriptorKind>& kinds) {
  for (int i = 0; i < descriptors_->count(); ++i) {
    const auto k = static_cast<DescriptorKind>(descriptors_->item(i)->data(Qt::UserRole).toInt());
    descriptors_->item(i)->setCheckState(std::find(kinds.begin(), kinds.end(), k) != kinds.end() ? Qt::Checked : Qt::Unchecked);
  }
}

MatchingRunRequest MatchingPanel::request() const {
  MatchingRunRequest r;
  for (int i = 0; i < descriptors_->count(); ++i) {
    if (descriptors_->item(i)->checkState() == Qt::Checked)
      r.descriptors.push_back(static_cast<DescriptorKind>(descriptors_->item(i)->data(Qt::UserRole).toInt()));
  }
  const int d = distance_->currentData().toInt();
  if (d >= 0) r.distance = static_cast<DistanceKind>(d);
  r.strategy = static_cast<MatchingStrategy>(strategy_->currentData().toInt());
  for (int g = 0; g < kJointGroupCount; ++g) {
    bool ok = false;
    const double v = theta_->item(g, 0)->text().toDouble(&ok);
    if (ok) r.groupTheta[static_cast<std::size_t>(g)] = v;
  }
  r.gallery = gallery_->text().toStdString();
  r.useFusion = skeletonSource() >= 0;
  r.fromThePerson = fromThePerson_->isChecked();
  r.sampling = samplingForm_->values();
  return r;
}

void MatchingPanel::start() {
  if (!dataset_ || !annotations_ || running()) return;
  const MatchingRunRequest r = request();
  if (r.descriptors.empty()) {
    status_->setText(tr("Choose at least one descriptor."));
    return;
  }
  run_->setEnabled(false);
  status_->setText(tr("Matching..."));
  auto dataset = std::make_shared<Dataset>(*dataset_);
  auto annotations = std::make_shared<Annotations>(*annotations_);
  const int run = skeletonSource();
  auto fusion = runs_ && run >= 0 && run < runs_->count() ? std::make_shared<FusionResults>(runs_->at(run).results) : nullptr;
  job_->run<MatchingRunOutput>(
      [dataset, annotations, fusion, r](const Progress& progress) {
        return runMatching(*dataset, *annotations, fusion.get(), r, progress);
      },
      [this](JobOutcome<MatchingRunOutput> done) {
        output_ = done.result ? std::move(*done.result) : MatchingRunOutput{};
        output_->error = done.message();
        if (done.error && !done.cancelled()) {
          try {  // an option said by its label, as the form shows it
            std::rethrow_exception(done.error);
          } catch (const Error& e) {
            output_->error = optionErrorText(e, matchingRunOptionSet().infos());
          } catch (...) {
          }
        }
        showOutput();
        emit finished();
      });
}

void MatchingPanel::waitForRun() { job_->wait(); }

void MatchingPanel::showOutput() {
  run_->setEnabled(true);
  if (!output_) return;
  if (!output_->error.isEmpty()) {
    status_->setText(tr("Failed: %1").arg(output_->error));
    return;
  }
  status_->setText(tr("%n method(s) evaluated", nullptr, static_cast<int>(output_->methods.size())));
  ChartData cmc;
  cmc.title = tr("Cumulative matching characteristic");
  cmc.xTitle = tr("Rank");
  cmc.yTitle = tr("Recognition rate (%)");
  cmc.integerX = true;
  cmc.yRange = std::make_pair(0.0, 100.0);
  summary_->setRowCount(static_cast<int>(output_->methods.size()));
  QSignalBlocker block(rankingMethod_);
  rankingMethod_->clear();
  int row = 0;
  for (const auto& m : output_->methods) {
    ChartSeries line;
    line.name = m.name;
    line.color = chartColor(row);
    line.style = ChartSeries::Style::LinePoints;
    const auto& rate = m.evaluation.metrics.cmc.rate;
    for (std::size_t r = 0; r < rate.size(); ++r) line.points.emplace_back(static_cast<double>(r + 1), 100.0 * rate[r]);
    cmc.series.push_back(std::move(line));
    const auto& mt = m.evaluation.metrics;
    auto* name = new QTableWidgetItem(m.name);
    name->setToolTip(m.name);
    summary_->setItem(row, 0, name);
    summary_->setItem(row, 1, new QTableWidgetItem(QString::number(100.0 * mt.rank1, 'f', 1)));
    summary_->setItem(row, 2, new QTableWidgetItem(QString::number(100.0 * mt.nAuc, 'f', 1)));
    summary_->setItem(row, 3, new QTableWidgetItem(QString::number(100.0 * mt.mAP, 'f', 1)));
    summary_->setItem(row, 4, new QTableWidgetItem(QString::number(mt.queries)));
    rankingMethod_->addItem(m.name);
    ++row;
  }
  if (!cmc.series.empty() && !cmc.series.front().points.empty())
    cmc.xRange = std::make_pair(1.0, std::max(2.0, cmc.series.front().points.back().x()));
  chart_->setData(std::move(cmc));
  showRankings(0);
}

void MatchingPanel::showRankings(int method) {
  rankings_->setRowCount(0);
  if (!output_ || method < 0 || method >= static_cast<int>(output_->methods.size())) return;
  const auto& ev = output_->methods[static_cast<std::size_t>(method)].evaluation;
  const int topK = kRankingTopK;
  rankings_->setColumnCount(3 + topK);
  QStringList headers{tr("Frame-set"), tr("Person"), tr("Rank")};
  for (int k = 1; k <= topK; ++k) headers << tr("#%1").arg(k);
  rankings_->setHorizontalHeaderLabels(headers);
  rankings_->setRowCount(static_cast<int>(ev.queries.size()));
  for (int r = 0; r < static_cast<int>(ev.queries.size()); ++r) {
    const auto& q = ev.queries[static_cast<std::size_t>(r)];
    auto* fs = new QTableWidgetItem(QString::number(q.frameset));
    fs->setData(Qt::UserRole, q.frameset);
    rankings_->setItem(r, 0, fs);
    rankings_->setItem(r, 1, new QTableWidgetItem(QString::fromStdString(q.person)));
    rankings_->setItem(r, 2, new QTableWidgetItem(q.rank > 0 ? QString::number(q.rank) : tr("absent")));
    for (int k = 0; k < topK && k < static_cast<int>(q.top.size()); ++k) {
      QString text = QString::fromStdString(q.top[static_cast<std::size_t>(k)]);
      if (k < static_cast<int>(q.distances.size())) text += QStringLiteral(" (%1)").arg(q.distances[static_cast<std::size_t>(k)], 0, 'f', 3);
      auto* item = new QTableWidgetItem(text);
      // Green for the right identity, red for a wrong one.
      item->setBackground(q.top[static_cast<std::size_t>(k)] == q.person ? QColor(60, 170, 80) : QColor(190, 60, 60));
      item->setForeground(Qt::white);
      rankings_->setItem(r, 3 + k, item);
    }
  }
  if (rankings_->rowCount() > 0) {
    rankings_->setCurrentCell(0, 0);
    showQuery(0);
  } else {
    browser_->setQuery(std::nullopt);
  }
}

void MatchingPanel::showQuery(int row) {
  const int method = rankingMethod_->currentIndex();
  if (!output_ || method < 0 || method >= static_cast<int>(output_->methods.size())) {
    browser_->setQuery(std::nullopt);
    return;
  }
  const MatchingMethodResult& m = output_->methods[static_cast<std::size_t>(method)];
  if (row < 0 || row >= static_cast<int>(m.evaluation.queries.size())) {
    browser_->setQuery(std::nullopt);
    return;
  }
  const ReidQueryResult& q = m.evaluation.queries[static_cast<std::size_t>(row)];
  auto cropsOf = [this](int observation) -> const std::vector<QImage>* {
    if (observation < 0 || observation >= static_cast<int>(output_->crops.size())) return nullptr;
    return &output_->crops[static_cast<std::size_t>(observation)];
  };
  RankingBrowserQuery bq;
  bq.title = q.rank > 0 ? tr("Query %1 in frame-set %2: rank %3").arg(QString::fromStdString(q.person)).arg(q.frameset).arg(q.rank)
                        : tr("Query %1 in frame-set %2: not in the gallery").arg(QString::fromStdString(q.person)).arg(q.frameset);
  if (const auto* crops = cropsOf(q.observation)) bq.crops = *crops;
  const auto& breakdowns = m.breakdowns[static_cast<std::size_t>(row)];
  for (std::size_t k = 0; k < breakdowns.size() && k < q.top.size(); ++k) {
    RankingBrowserEntry e;
    e.identity = QString::fromStdString(q.top[k]);
    e.distance = q.distances[k];
    e.right = q.top[k] == q.person;
    e.contribution = breakdowns[k].contribution;
    e.jointDistance = breakdowns[k].jointDistance;
    // The thumbnail: the identity's first gallery observation, its first view with a crop.
    const auto& ids = m.evaluation.galleryIdentities;
    const auto it = std::find(ids.begin(), ids.end(), q.top[k]);
    if (it != ids.end()) {
      for (int o : m.evaluation.galleryObservations[static_cast<std::size_t>(it - ids.begin())]) {
        if (const auto* crops = cropsOf(o)) {
          for (const QImage& c : *crops)
            if (!c.isNull()) {
              e.thumbnail = c;
              break;
            }
        }
        if (!e.thumbnail.isNull()) break;
      }
    }
    bq.entries.push_back(std::move(e));
  }
  browser_->setQuery(std::move(bq));
}

void MatchingPanel::setGallery(const QString& text) {
  gallery_->setText(text);
  pickerFromGallery();
}

void MatchingPanel::galleryFromPicker() {
  // Everybody on the same frame-sets: the short form; otherwise person=frame-sets.
  std::vector<QStringList> perRow;
  for (int r = 0; r < galleryTable_->rowCount(); ++r) {
    QStringList list;
    for (int c = 0; c < galleryTable_->columnCount(); ++c)
      if (galleryTable_->item(r, c) && galleryTable_->item(r, c)->checkState() == Qt::Checked)
        list << galleryTable_->horizontalHeaderItem(c)->text();
    perRow.push_back(list);
  }
  const bool same = !perRow.empty() && std::all_of(perRow.begin(), perRow.end(), [&](const QStringList& l) { return l == perRow.front(); });
  QString text;
  if (same) {
    text = perRow.front().join(',');
  } else {
    QStringList parts;
    for (int r = 0; r < galleryTable_->rowCount(); ++r)
      if (!perRow[static_cast<std::size_t>(r)].isEmpty())
        parts << galleryTable_->verticalHeaderItem(r)->text() + '=' + perRow[static_cast<std::size_t>(r)].join(',');
    text = parts.join(';');
  }
  gallery_->setText(text);
}

void MatchingPanel::pickerFromGallery() {
  std::optional<GallerySelection> selection;
  try {
    selection = parseGallerySelection(gallery_->text().toStdString());
  } catch (const std::exception& e) {
    status_->setText(QString::fromStdString(e.what()));
    return;
  }
  {
    const QSignalBlocker blockToggle(leaveOneOut_);
    leaveOneOut_->setChecked(selection->leaveOneOut);
  }
  // Leave-one-out has no fixed model frame-sets to pick.
  gallery_->setEnabled(!selection->leaveOneOut);
  pickGallery_->setEnabled(!selection->leaveOneOut);
  galleryTable_->setEnabled(!selection->leaveOneOut);
  QSignalBlocker block(galleryTable_);
  for (int r = 0; r < galleryTable_->rowCount(); ++r)
    for (int c = 0; c < galleryTable_->columnCount(); ++c) {
      const std::string person = galleryTable_->verticalHeaderItem(r)->text().toStdString();
      const int fs = galleryTable_->horizontalHeaderItem(c)->text().toInt();
      galleryTable_->item(r, c)->setCheckState(selection->contains(fs, person) ? Qt::Checked : Qt::Unchecked);
    }
}

}  // namespace mvreid
