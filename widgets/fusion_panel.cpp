#include "fusion_panel.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <initializer_list>
#include <map>

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QRegularExpressionValidator>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSpinBox>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtConcurrent>

#include "dataset/detection_source.hpp"
#include "dataset/simulated_detector.hpp"
#include "fusion/fusion_comparison.hpp"
#include "fusion/fusion_evaluation.hpp"
#include "pipeline/fusion_run.hpp"
#include "pipeline/fusion_run_files.hpp"
#include "tracking/tracking_options.hpp"
#include "widgets/adaptive_splitter.hpp"
#include "widgets/chart_view.hpp"
#include "widgets/fusion_runs.hpp"
#include "widgets/studio_paths.hpp"

namespace mvreid {
namespace {

constexpr const char* kSettingsGroup = "fusion";

QString px(double v) { return QString::number(v, 'f', 1); }

QTableWidgetItem* numberItem(const std::optional<double>& v, int decimals = 1) {
  auto* item = new QTableWidgetItem(v && std::isfinite(*v) ? QString::number(*v, 'f', decimals) : QStringLiteral("-"));
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

QTableWidgetItem* countItem(int n) {
  auto* item = new QTableWidgetItem(QString::number(n));
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

// "1, 1.5" <-> {1, 1.5}; a piece that is not a number reads as NaN, which the detector's option
// check refuses with its message.
std::vector<double> scalesFromText(const QString& text) {
  std::vector<double> scales;
  for (const QString& piece : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
    if (piece.trimmed().isEmpty()) continue;
    bool ok = false;
    const double v = piece.trimmed().toDouble(&ok);
    scales.push_back(ok ? v : std::nan(""));
  }
  return scales;
}

QString scalesText(const std::vector<double>& scales) {
  QStringList pieces;
  for (double s : scales) pieces << QString::number(s);
  return pieces.join(QLatin1Char(','));
}

}  // namespace

FusionRunOutput runFusion(const Dataset& dataset, const Annotations& truth, const FusionRunOptions& options,
                          const Progress& progress) {
  FusionRunOutput out;
  out.path = QString::fromStdString(options.output.string());
  try {
    FusionRun run = fuseDataset(dataset, options, progress, &truth);
    out.results = std::move(run.results);
    out.cancelled = run.cancelled;
    if (out.cancelled) return out;
    progress(run.selected, run.selected, "evaluating");
    out.report = evaluateFusionResults(truth, {out.results}).evaluation.report();
  } catch (const Cancelled&) {
    out.cancelled = true;
  } catch (const std::exception& e) {
    out.error = QString::fromStdString(e.what());
  }
  return out;
}

FusionPanel::FusionPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);

  auto* buttons = new QHBoxLayout();
  run_ = new QPushButton(tr("Run on selected frame-sets"), this);
  run_->setToolTip(tr("Fuse the frame-sets selected in the Frame-sets list (Ctrl+R)"));
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setEnabled(false);
  progress_ = new QProgressBar(this);
  progress_->setMinimumWidth(60);
  settingsButton_ = new QToolButton(this);
  settingsButton_->setObjectName(QStringLiteral("fusionSettings"));
  settingsButton_->setText(tr("Settings"));
  settingsButton_->setCheckable(true);
  settingsButton_->setChecked(true);
  settingsButton_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  settingsButton_->setArrowType(Qt::DownArrow);
  settingsButton_->setToolTip(tr("Show or hide the method and detector settings"));
  buttons->addWidget(settingsButton_);
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  buttons->addWidget(progress_, 1);
  layout->addLayout(buttons);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("fusionStatus"));
  status_->setWordWrap(true);
  status_->hide();
  layout->addWidget(status_);

  // Settings: a compact form, fields at their natural width.
  auto* settings = new QWidget(this);
  auto* form = new QFormLayout(settings);
  form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
  form->setContentsMargins(2, 2, 2, 2);
  form->setVerticalSpacing(3);
  method_ = new QComboBox(settings);
  method_->addItem(tr("Best detections"), QStringLiteral("best"));
  method_->addItem(tr("Parts-cluster centroids"), QStringLiteral("centroid"));
  method_->addItem(tr("Minimum reprojection error (MRE)"), QStringLiteral("mre"));
  method_->setCurrentIndex(2);
  const FusionRunOptions defaults;
  k_ = new QSpinBox(settings);
  k_->setRange(1, 50);
  k_->setValue(defaults.fusion.fusion.k);
  flip_ = new QCheckBox(tr("Flip-aware"), settings);
  flip_->setObjectName(QStringLiteral("flipAware"));
  flip_->setToolTip(tr("Also try every candidate with left and right exchanged"));
  robust_ = new QCheckBox(tr("Robust views"), settings);
  robust_->setToolTip(tr("Drop a view whose error dominates (3 or more views)"));
  robustJoints_ = new QCheckBox(tr("Robust joints"), settings);
  robustJoints_->setToolTip(tr("Per joint seen in 3 or more views, leave out the view that dominates its error"));
  robustJoints_->setObjectName(QStringLiteral("robustJoints"));
  floorPass_ = new QCheckBox(tr("Fuse on the floor"), settings);
  floorPass_->setObjectName(QStringLiteral("floorPass"));
  floorPass_->setToolTip(tr("Fuse twice: find the floor under the people of the first fusion, then fuse again on it "
                            "(legs that do not reach it left out, people who do not stand on it refused)"));
  worldUp_ = new QComboBox(settings);
  worldUp_->setObjectName(QStringLiteral("worldUp"));
  worldUp_->addItem(tr("From the people"), QString());
  for (const char* axis : {"x", "y", "z", "-x", "-y", "-z"}) worldUp_->addItem(QString::fromLatin1(axis), QString::fromLatin1(axis));
  worldUp_->setToolTip(tr("The calibration world's up axis (-y for CMU Panoptic, z for Pose2Sim): the floor stays level along it"));
  minViews_ = new QSpinBox(settings);
  minViews_->setObjectName(QStringLiteral("minViews"));
  minViews_->setRange(0, 64);
  minViews_->setValue(defaults.fusion.association.minViews);
  minViews_->setSpecialValueText(tr("Automatic"));
  minViews_->setToolTip(tr("Views a person must be seen in (automatic: 3 on rigs of 4 or more cameras, else 2)"));
  hiddenPairs_ = new QCheckBox(tr("Two-view people behind others"), settings);
  hiddenPairs_->setObjectName(QStringLiteral("hiddenPairs"));
  hiddenPairs_->setChecked(defaults.fusion.association.hiddenPairs);
  hiddenPairs_->setToolTip(tr("On the floor, with 3 views required on a rig of 4 or more cameras: also a person seen "
                              "in 2 views whom every other view explains (someone nearer stands in front)"));
  // Tracking, as `mvreid fuse --track` takes it.
  track_ = new QCheckBox(tr("Follow people over frame-sets"), settings);
  track_->setObjectName(QStringLiteral("track"));
  track_->setToolTip(tr("Link each frame-set's people into tracks, fill short gaps and label every person with "
                        "its track"));
  smoothing_ = new QComboBox(settings);
  smoothing_->setObjectName(QStringLiteral("trackSmoothing"));
  smoothing_->addItem(tr("None"), QStringLiteral("none"));
  smoothing_->addItem(tr("Butterworth (zero lag)"), QStringLiteral("butterworth"));
  smoothing_->addItem(tr("One-euro (causal)"), QStringLiteral("one-euro"));
  smoothing_->setToolTip(tr("Smooth each track's joints over time (Butterworth needs a frame-set rate above twice "
                            "its 6 Hz cut-off)"));
  bonePrior_ = new QCheckBox(tr("Bone-length prior"), settings);
  bonePrior_->setObjectName(QStringLiteral("bonePrior"));
  bonePrior_->setToolTip(tr("Fuse each frame-set again with the track's median bone lengths as a soft prior"));
  consistentFacing_ = new QCheckBox(tr("Consistent facing"), settings);
  consistentFacing_->setObjectName(QStringLiteral("consistentFacing"));
  consistentFacing_->setToolTip(tr("Exchange left and right where that keeps a track facing the same way within "
                                   "1 s (wrong for people who turn quickly)"));
  const auto trackingEnabled = [this](bool on) {
    for (QWidget* w : std::initializer_list<QWidget*>{smoothing_, bonePrior_, consistentFacing_}) w->setEnabled(on);
  };
  connect(track_, &QCheckBox::toggled, this, trackingEnabled);
  trackingEnabled(false);
  // The MRE search, as `mvreid fuse --search` takes it.
  search_ = new QComboBox(settings);
  search_->setObjectName(QStringLiteral("mreSearch"));
  search_->addItem(tr("Auto (exact on small spaces)"), QStringLiteral("auto"));
  search_->addItem(tr("Exact"), QStringLiteral("exact"));
  search_->addItem(tr("Fast (large rigs)"), QStringLiteral("fast"));
  search_->setToolTip(tr("Exact is proven minimal; fast scales to many cameras and says per person whether its "
                         "answer is proven"));
  detector_ = new QComboBox(settings);
  detector_->setObjectName(QStringLiteral("detector"));
  // Item data: "simulated", "pbd", or an imported source's name (added by setDataset).
  detector_->addItem(tr("Simulated (from the annotations)"), QStringLiteral("simulated"));
  detector_->addItem(tr("Parts-based detector (PBD)"), QStringLiteral("pbd"));
  model_ = new QLineEdit(settings);
  model_->setObjectName(QStringLiteral("model"));
  model_->setPlaceholderText(tr("PARSE_model.mat"));
  model_->setMinimumWidth(160);
  model_->setEnabled(false);
  auto* browse = new QPushButton(tr("Browse..."), settings);
  browse->setEnabled(false);
  // The detector's options, as `mvreid fuse --detector pbd` takes them.
  const DetectOptions pbd = defaults.pbd;
  auto sizeBox = [settings, this](const char* name, double value) {
    auto* box = new QSpinBox(settings);
    box->setObjectName(QString::fromLatin1(name));
    box->setRange(16, 4096);
    box->setSuffix(tr(" px"));
    box->setValue(static_cast<int>(value));
    box->setEnabled(false);
    return box;
  };
  detectWidth_ = sizeBox("detectWidth", pbd.targetWidth);
  detectHeight_ = sizeBox("detectHeight", pbd.targetHeight);
  detectWidth_->setToolTip(tr("Images are downscaled to fit this size before detection"));
  detectHeight_->setToolTip(detectWidth_->toolTip());
  nms_ = new QDoubleSpinBox(settings);
  nms_->setObjectName(QStringLiteral("nmsOverlap"));
  nms_->setRange(0.0, 1.0);
  nms_->setSingleStep(0.05);
  nms_->setSpecialValueText(tr("off"));
  nms_->setValue(pbd.nms ? pbd.nmsOverlap : 0.0);
  nms_->setToolTip(tr("Non-maximum suppression overlap (the original uses 0.1); off keeps the candidates around "
                      "each person for grouping"));
  nms_->setEnabled(false);
  pbdCandidates_ = new QSpinBox(settings);
  pbdCandidates_->setObjectName(QStringLiteral("pbdCandidates"));
  pbdCandidates_->setRange(1, 2000);
  pbdCandidates_->setValue(pbd.topK);
  pbdCandidates_->setEnabled(false);
  detectScales_ = new QLineEdit(scalesText(pbd.scales), settings);
  detectScales_->setObjectName(QStringLiteral("detectScales"));
  detectScales_->setValidator(new QRegularExpressionValidator(
      QRegularExpression(QStringLiteral(R"(\s*\d*\.?\d*(\s*,\s*\d*\.?\d*)*\s*)")), detectScales_));
  detectScales_->setToolTip(tr("Multiples of the detection size to detect at, separated by commas (e.g. 1,1.5,2): "
                               "people too small for the model at the detection size are found at a larger one"));
  detectScales_->setEnabled(false);
  connect(detector_, &QComboBox::currentIndexChanged, this, [this, browse](int i) {
    if (!listingDetectors_) preferredDetector_ = detector_->currentData().toString();
    for (QWidget* w : std::initializer_list<QWidget*>{model_, browse, detectWidth_, detectHeight_, detectScales_, nms_,
                                                           pbdCandidates_})
      w->setEnabled(i == 1);
  });
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Parts model"), model_->text(), tr("MATLAB models (*.mat)"));
    if (!f.isEmpty()) model_->setText(f);
  });
  runsFolder_ = new QLineEdit(settings);
  runsFolder_->setObjectName(QStringLiteral("runsFolder"));
  runsFolder_->setPlaceholderText(tr("the dataset's runs/ folder"));
  runsFolder_->setToolTip(tr("Every run is saved here as it goes (a results file per run)"));
  runsFolder_->setMinimumWidth(160);
  auto* chooseFolder = new QPushButton(tr("Choose..."), settings);
  connect(chooseFolder, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Save runs in"), runsFolder());
    if (!d.isEmpty()) runsFolder_->setText(d);
  });
  auto row = [settings](QWidget* a, QWidget* b, QWidget* c = nullptr) {
    auto* w = new QWidget(settings);
    auto* l = new QHBoxLayout(w);
    l->setContentsMargins(0, 0, 0, 0);
    for (QWidget* x : {a, b, c})
      if (x) l->addWidget(x);
    return w;
  };
  form->addRow(tr("Method"), method_);
  form->addRow(tr("Candidates per view (k)"), k_);
  auto* options = new QWidget(settings);
  auto* ol = new QVBoxLayout(options);
  ol->setContentsMargins(0, 0, 0, 0);
  ol->setSpacing(2);
  for (QCheckBox* box : {flip_, robust_, robustJoints_, floorPass_}) ol->addWidget(box);
  form->addRow(tr("Options"), options);
  form->addRow(tr("World up"), worldUp_);
  form->addRow(tr("Minimum views"), minViews_);
  form->addRow(QString(), hiddenPairs_);
  auto* tracking = new QWidget(settings);
  auto* tl = new QVBoxLayout(tracking);
  tl->setContentsMargins(0, 0, 0, 0);
  tl->setSpacing(2);
  tl->addWidget(track_);
  tl->addWidget(row(new QLabel(tr("Smoothing"), settings), smoothing_));
  tl->addWidget(bonePrior_);
  tl->addWidget(consistentFacing_);
  form->addRow(tr("Tracking"), tracking);
  form->addRow(tr("MRE search"), search_);
  form->addRow(tr("Detector"), detector_);
  form->addRow(tr("Model"), row(model_, browse));
  form->addRow(tr("Detection size"), row(detectWidth_, new QLabel(QStringLiteral("x"), settings), detectHeight_));
  form->addRow(tr("Detection scales"), detectScales_);
  form->addRow(tr("NMS overlap"), nms_);
  form->addRow(tr("Detector candidates per view"), pbdCandidates_);
  form->addRow(tr("Save runs in"), row(runsFolder_, chooseFolder));
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(settings);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setMinimumHeight(80);

  auto* results = new QWidget(this);
  auto* rl = new QVBoxLayout(results);
  rl->setContentsMargins(0, 0, 0, 0);
  summary_ = new QLabel(results);
  summary_->setObjectName(QStringLiteral("fusionSummary"));
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  rl->addWidget(summary_);
  auto* split = new AdaptiveSplitter(results, 2.2);
  table_ = new QTableWidget(results);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->setMinimumHeight(60);
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) {
    emit frameSetActivated(table_->item(row, 0)->data(Qt::UserRole).toInt());
  });
  chart_ = new ChartView(results);
  chart_->setObjectName(QStringLiteral("fusionChart"));
  connect(chart_, &ChartView::pointClicked, this, [this](int, int, QPointF p) { emit frameSetActivated(static_cast<int>(std::lround(p.x()))); });
  split->addWidget(table_);
  split->addWidget(chart_);
  split->setWeights({2, 3});
  rl->addWidget(split, 1);

  connect(settingsButton_, &QToolButton::clicked, this, [this] { settingsChosen_ = true; });
  connect(settingsButton_, &QToolButton::toggled, scroll, [this, scroll](bool on) {
    scroll->setVisible(on);
    settingsButton_->setArrowType(on ? Qt::DownArrow : Qt::RightArrow);
  });
  auto* outer = new AdaptiveSplitter(this, 1.8);
  outer->addWidget(scroll);
  outer->addWidget(results);
  outer->setWeights({1, 2});
  layout->addWidget(outer, 1);

  connect(run_, &QPushButton::clicked, this, &FusionPanel::start);
  connect(cancel_, &QPushButton::clicked, this, &FusionPanel::cancel);
  connect(&watcher_, &QFutureWatcher<FusionRunOutput>::finished, this, &FusionPanel::runFinished);
  loadSettings();
  showRun(nullptr);
}

FusionPanel::~FusionPanel() {
  saveSettings();
  cancel();
  watcher_.waitForFinished();
}

void FusionPanel::loadSettings() {
  QSettings s;
  s.beginGroup(kSettingsGroup);
  const int m = method_->findData(s.value("method", method_->currentData()).toString());
  if (m >= 0) method_->setCurrentIndex(m);
  k_->setValue(s.value("k", k_->value()).toInt());
  flip_->setChecked(s.value("flip", false).toBool());
  robust_->setChecked(s.value("robust", false).toBool());
  robustJoints_->setChecked(s.value("robust_joints", false).toBool());
  floorPass_->setChecked(s.value("floor_pass", false).toBool());
  worldUp_->setCurrentIndex(std::max(0, worldUp_->findData(s.value("up", QString()).toString())));
  minViews_->setValue(s.value("min_views", minViews_->value()).toInt());
  hiddenPairs_->setChecked(s.value("hidden_pairs", true).toBool());
  track_->setChecked(s.value("track", false).toBool());
  smoothing_->setCurrentIndex(std::max(0, smoothing_->findData(s.value("track_filter", QStringLiteral("none")).toString())));
  bonePrior_->setChecked(s.value("bone_prior", false).toBool());
  consistentFacing_->setChecked(s.value("consistent_facing", false).toBool());
  search_->setCurrentIndex(std::max(0, search_->findData(s.value("search", QStringLiteral("auto")).toString())));
  // An imported source is only listed once its dataset is open (setDataset).
  preferredDetector_ = s.value("detector", QStringLiteral("simulated")).toString();
  listingDetectors_ = true;
  detector_->setCurrentIndex(std::max(0, detector_->findData(preferredDetector_)));
  listingDetectors_ = false;
  // The shared PARSE model when the user never chose one.
  const auto shared = sharedDataRoot() / "models" / "PARSE_model.mat";
  model_->setText(s.value("model", std::filesystem::exists(shared) ? QString::fromStdString(shared.string()) : QString()).toString());
  detectWidth_->setValue(s.value("target_width", detectWidth_->value()).toInt());
  detectHeight_->setValue(s.value("target_height", detectHeight_->value()).toInt());
  nms_->setValue(s.value("nms", nms_->value()).toDouble());
  pbdCandidates_->setValue(s.value("candidates", pbdCandidates_->value()).toInt());
  detectScales_->setText(s.value("scales", detectScales_->text()).toString());
}

void FusionPanel::saveSettings() const {
  QSettings s;
  s.beginGroup(kSettingsGroup);
  s.setValue("method", method_->currentData());
  s.setValue("k", k_->value());
  s.setValue("flip", flip_->isChecked());
  s.setValue("robust", robust_->isChecked());
  s.setValue("robust_joints", robustJoints_->isChecked());
  s.setValue("floor_pass", floorPass_->isChecked());
  s.setValue("up", worldUp_->currentData());
  s.setValue("min_views", minViews_->value());
  s.setValue("hidden_pairs", hiddenPairs_->isChecked());
  s.setValue("track", track_->isChecked());
  s.setValue("track_filter", smoothing_->currentData());
  s.setValue("bone_prior", bonePrior_->isChecked());
  s.setValue("consistent_facing", consistentFacing_->isChecked());
  s.setValue("search", search_->currentData());
  s.setValue("detector", preferredDetector_);
  s.setValue("model", model_->text());
  s.setValue("target_width", detectWidth_->value());
  s.setValue("target_height", detectHeight_->value());
  s.setValue("nms", nms_->value());
  s.setValue("candidates", pbdCandidates_->value());
  s.setValue("scales", detectScales_->text());
}

void FusionPanel::setRuns(FusionRuns* runs) {
  if (runs_) disconnect(runs_, nullptr, this, nullptr);
  runs_ = runs;
  if (runs_) connect(runs_, &FusionRuns::currentChanged, this, [this] { showRun(runs_->currentRun()); });
  showRun(runs_ ? runs_->currentRun() : nullptr);
}

void FusionPanel::setDataset(const Dataset* dataset, const Annotations* truth) {
  cancel();
  watcher_.waitForFinished();
  dataset_ = dataset;
  truth_ = truth;
  // Imported detections of this dataset, one entry per source, after PBD and simulated.
  const QString current = detector_->currentData().toString();
  listingDetectors_ = true;
  while (detector_->count() > 2) detector_->removeItem(2);
  if (dataset_)
    for (const std::string& name : detectionSourceNames(*dataset_))
      detector_->addItem(tr("Imported: %1").arg(QString::fromStdString(name)), QString::fromStdString(name));
  const int preferred = detector_->findData(preferredDetector_);
  detector_->setCurrentIndex(preferred >= 0 ? preferred : std::max(0, detector_->findData(current)));
  listingDetectors_ = false;
  output_.reset();
  runsFolder_->clear();
  setStatus({});
  showRun(runs_ ? runs_->currentRun() : nullptr);
}

void FusionPanel::setMethod(FusionMethod method) {
  const int i = method_->findData(QString::fromUtf8(fusionMethodName(method).data()));
  if (i >= 0) method_->setCurrentIndex(i);
}

void FusionPanel::setSettingsVisible(bool on) { settingsButton_->setChecked(on); }

void FusionPanel::setRunsFolder(const QString& folder) { runsFolder_->setText(folder); }

QString FusionPanel::runsFolder() const {
  if (!runsFolder_->text().trimmed().isEmpty()) return runsFolder_->text().trimmed();
  return dataset_ ? QString::fromStdString(defaultFusionRunsFolder(dataset_->folder).string()) : QString();
}

FusionRunOptions FusionPanel::runOptions() const {
  FusionRunOptions r;
  FusionOptions& fusion = r.fusion.fusion;
  fusion.method = fusionMethodFromName(method_->currentData().toString().toStdString());
  fusion.k = k_->value();
  fusion.flipAware = flip_->isChecked();
  fusion.robust = robust_->isChecked();
  fusion.robustJoints = robustJoints_->isChecked();
  r.floorPass = floorPass_->isChecked();
  if (const QString up = worldUp_->currentData().toString(); !up.isEmpty()) r.up = worldAxisFromName(up.toStdString());
  r.fusion.association.minViews = minViews_->value();
  r.fusion.association.hiddenPairs = hiddenPairs_->isChecked();
  r.tracking.enabled = track_->isChecked();
  if (r.tracking.enabled) {
    r.tracking.filter = temporalFilterFromName(smoothing_->currentData().toString().toStdString());
    r.tracking.bonePrior = bonePrior_->isChecked();
    r.tracking.consistentFacing = consistentFacing_->isChecked();
  }
  fusion.search = mreSearchModeFromName(search_->currentData().toString().toStdString());
  const int d = detector_->currentIndex();
  r.detector = d == 0 ? FusionDetector::Simulated : d == 1 ? FusionDetector::Pbd : FusionDetector::Imported;
  if (r.detector == FusionDetector::Imported) r.source = detector_->currentData().toString().toStdString();
  r.model = model_->text().toStdString();
  r.pbd.targetWidth = detectWidth_->value();
  r.pbd.targetHeight = detectHeight_->value();
  r.pbd.nms = nms_->value() > 0.0;
  if (r.pbd.nms) r.pbd.nmsOverlap = nms_->value();
  r.pbd.topK = pbdCandidates_->value();
  r.pbd.scales = scalesFromText(detectScales_->text());
  if (selection_) r.framesets = selection_();
  if (r.framesets.empty() && dataset_) r.framesets = frameSetIndices(*dataset_);
  return r;
}

void FusionPanel::setStatus(const QString& text) {
  status_->setText(text);
  status_->setVisible(!text.isEmpty());
}

void FusionPanel::start() {
  if (!dataset_ || !truth_ || running()) return;
  saveSettings();
  FusionRunOptions r = runOptions();
  if (r.detector == FusionDetector::Pbd && r.model.empty()) {
    setStatus(tr("The parts-based detector needs a model file."));
    return;
  }
  // The run's file, named after its start, method and detector.
  const std::filesystem::path folder = runsFolder().toStdString();
  FusionResults named;
  named.options = r.fusion.fusion;
  named.detector = r.detector == FusionDetector::Simulated ? std::string(kSimulatedDetectorName)
                   : r.detector == FusionDetector::Pbd     ? std::string("pbd")
                                                           : "imported-" + r.source;
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    setStatus(tr("Cannot save runs in %1: %2").arg(runsFolder(), QString::fromStdString(ec.message())));
    return;
  }
  r.output = newFusionRunPath(folder, named, std::time(nullptr));
  cancelFlag_ = std::make_shared<std::atomic<bool>>(false);
  started_ = r.framesets.size();
  progress_->setRange(0, static_cast<int>(r.framesets.size()));
  progress_->setValue(0);
  run_->setEnabled(false);
  cancel_->setEnabled(true);
  setStatus(tr("Running on %n frame-set(s)...", nullptr, static_cast<int>(r.framesets.size())));
  // The worker sees copies, so the GUI may change the annotations meanwhile.
  auto dataset = std::make_shared<Dataset>(*dataset_);
  auto truth = std::make_shared<Annotations>(*truth_);
  auto flag = cancelFlag_;
  QPointer<QProgressBar> bar(progress_);
  watcher_.setFuture(QtConcurrent::run([dataset, truth, r, flag, bar] {
    Progress progress;
    progress.cancel = flag.get();
    progress.report = [bar](std::size_t done, std::size_t, const std::string&) {
      QMetaObject::invokeMethod(bar, [bar, done] {
        if (bar) bar->setValue(static_cast<int>(done));
      }, Qt::QueuedConnection);
    };
    return runFusion(*dataset, *truth, r, progress);
  }));
}

void FusionPanel::cancel() {
  if (cancelFlag_) cancelFlag_->store(true);
}

void FusionPanel::waitForRun() {
  watcher_.waitForFinished();
  QCoreApplication::processEvents();
}

void FusionPanel::runFinished() {
  output_ = watcher_.result();
  run_->setEnabled(true);
  cancel_->setEnabled(false);
  const FusionRunOutput& out = *output_;
  const QString shown = runs_ && runs_->currentRun() ? runs_->currentRun()->description : tr("no run");
  if (!out.error.isEmpty()) {
    setStatus(tr("Failed: %1").arg(out.error));
  } else if (out.cancelled) {
    // What finished is in the file; it is listed, and the table and views keep the run they showed.
    const int done = static_cast<int>(out.results.framesets.size());
    if (done == 0) {
      std::error_code ec;
      std::filesystem::remove(out.path.toStdString(), ec);
      setStatus(tr("Cancelled before the first frame-set; still showing %1.").arg(shown));
    } else {
      if (runs_) runs_->add(out.path, out.results, true, false);
      setStatus(tr("Cancelled after %1 of %2 frame-sets: kept as an incomplete run in the Runs list; still showing %3.")
                    .arg(done)
                    .arg(started_)
                    .arg(shown));
    }
  } else {
    progress_->setValue(progress_->maximum());
    setStatus({});  // the main window's status bar says where it went
    if (runs_) runs_->add(out.path, out.results, false, true);
  }
  emit finished();
}

void FusionPanel::refresh() { showRun(runs_ ? runs_->currentRun() : nullptr); }

void FusionPanel::showRun(const FusionRunEntry* run) {
  table_->setRowCount(0);
  if (!run) {
    summary_->setText(dataset_ ? tr("No fusion run yet: choose the method and the detector, select frame-sets and run "
                                    "(or File > Open results).")
                               : QString());
    chart_->setData({});
    return;
  }
  // A run to read: the settings fold away unless the user opened them.
  if (!settingsChosen_) setSettingsVisible(false);
  const FusionResults& results = run->results;
  const FusionResultsSummary& s = run->summary;
  std::optional<PoseEvaluationReport> report;
  if (truth_) report = FusionRuns::evaluate(results, *truth_);
  const std::string fusedName = fusionSeriesName(results);
  // The single-camera baseline is the detector's best candidate: say which detector.
  const std::string& used = results.detector;
  const QString detector = used == kSimulatedDetectorName ? tr("simulated")
                           : used == "pbd"                ? tr("PBD")
                                                          : QString::fromStdString(used);

  // What is known without ground truth first; the pose errors only where annotations exist.
  QStringList lines;
  lines << tr("<b>%1</b>%2").arg(run->description.toHtmlEscaped(),
                                  results.complete ? QString() : tr(" (incomplete: stopped before the end)"));
  QString people = tr("%n frame-set(s)", nullptr, s.framesets) + QStringLiteral(", ") + tr("%n people", nullptr, s.people);
  if (s.people > 0) people += tr("; mean reprojection error %1 px").arg(px(s.reprojectionErrorPx));
  lines << people;
  if (s.floor && s.stature) {
    QString floor = tr("Floor under %n ankle(s); statures %1 / %2 / %3 m (min / median / max)", nullptr, s.floor->support)
                        .arg(s.stature->min, 0, 'f', 2)
                        .arg(s.stature->median, 0, 'f', 2)
                        .arg(s.stature->max, 0, 'f', 2);
    if (s.implausible.empty()) {
      floor += tr("; everybody stands on it");
    } else {
      QStringList who;
      for (const auto& id : s.implausible) who << tr("frame-set %1 person %2").arg(id.frameset).arg(id.person);
      floor += tr("; %n implausible (not standing on it): %1", nullptr, static_cast<int>(s.implausible.size())).arg(who.join(QStringLiteral(", ")));
    }
    lines << floor;
  } else if (s.people > 0) {
    lines << tr("No floor found under the people (too few ankles)");
  }
  std::map<int, double> single, fused;
  if (report) {
    if (const auto* v = perPictureSeries(*report, kSingleCameraSeries)) single = frameSetMeans(*report, *v);
    if (const auto* v = perPictureSeries(*report, fusedName)) fused = frameSetMeans(*report, *v);
    const SeriesSummary* fs = report->find(fusedName);
    const SeriesSummary* sc = report->find(kSingleCameraSeries);
    lines << tr("Against the annotations (%n picture(s)): mean pose error single camera %1 px, fused %2 px", nullptr,
                static_cast<int>(report->pictures.size()))
                 .arg(sc ? px(sc->meanTotalErrorPx) : QStringLiteral("-"), fs ? px(fs->meanTotalErrorPx) : QStringLiteral("-"));
  } else {
    lines << tr("No annotated person matches a fused one: no pose error to show.");
  }
  summary_->setText(lines.join(QStringLiteral("<br>")));

  QStringList headers{tr("Frame-set"), tr("People"), tr("Reprojection (px)"), tr("Implausible")};
  if (report) headers << tr("Best detection, %1 (px)").arg(detector) << tr("Fused, %1 (px)").arg(QString::fromStdString(fusedName));
  table_->setColumnCount(static_cast<int>(headers.size()));
  table_->setHorizontalHeaderLabels(headers);
  table_->setRowCount(static_cast<int>(s.perFrameSet.size()));
  auto lookup = [](const std::map<int, double>& m, int fs) -> std::optional<double> {
    const auto it = m.find(fs);
    return it == m.end() ? std::nullopt : std::optional<double>(it->second);
  };
  for (int r = 0; r < static_cast<int>(s.perFrameSet.size()); ++r) {
    const FrameSetFusionSummary& f = s.perFrameSet[static_cast<std::size_t>(r)];
    auto* idx = countItem(f.frameset);
    idx->setData(Qt::UserRole, f.frameset);
    table_->setItem(r, 0, idx);
    table_->setItem(r, 1, countItem(f.people));
    table_->setItem(r, 2, numberItem(f.people ? std::optional<double>(f.reprojectionErrorPx) : std::nullopt));
    table_->setItem(r, 3, countItem(f.implausible));
    if (report) {
      table_->setItem(r, 4, numberItem(lookup(single, f.frameset)));
      table_->setItem(r, 5, numberItem(lookup(fused, f.frameset)));
    }
  }

  // Per picture over the frame-sets: a dot per picture, a line through the frame-set means.
  ChartData chart;
  chart.xTitle = tr("Frame-set");
  chart.integerX = true;
  auto addSeries = [&](const QString& name, QColor color, const std::vector<QPointF>& points, const std::vector<QString>& labels,
                       const std::map<int, double>& means) {
    ChartSeries dots;
    dots.name = name + tr(" (pictures)");
    dots.color = color.lighter(150);
    dots.style = ChartSeries::Style::Points;
    dots.points = points;
    dots.labels = labels;
    dots.inLegend = false;
    chart.series.push_back(dots);
    ChartSeries line;
    line.name = name;
    line.color = color;
    line.style = ChartSeries::Style::LinePoints;
    for (const auto& [fs, v] : means) line.points.emplace_back(fs, v);
    chart.series.push_back(line);
  };
  if (report) {
    chart.title = tr("Pose error per picture (eq. 4.1), %1 detector").arg(detector);
    chart.yTitle = tr("Error (px)");
    auto pictures = [&](const std::vector<double>* v, std::vector<QPointF>& points, std::vector<QString>& labels) {
      for (std::size_t i = 0; v && i < v->size() && i < report->pictures.size(); ++i) {
        if (!std::isfinite((*v)[i])) continue;
        points.emplace_back(report->pictures[i].frameset, (*v)[i]);
        labels.push_back(QString::fromStdString(report->pictures[i].label()));
      }
    };
    std::vector<QPointF> p;
    std::vector<QString> l;
    pictures(perPictureSeries(*report, kSingleCameraSeries), p, l);
    addSeries(tr("single camera"), chartColor(0), p, l, single);
    p.clear(), l.clear();
    pictures(perPictureSeries(*report, fusedName), p, l);
    addSeries(QString::fromStdString(fusedName), chartColor(1), p, l, fused);
    if (!report->reprojectionErrorPx.empty()) {
      p.clear(), l.clear();
      pictures(&report->reprojectionErrorPx, p, l);
      addSeries(tr("reprojection"), chartColor(2), p, l, frameSetMeans(*report, report->reprojectionErrorPx));
    }
  } else {
    chart.title = tr("Reprojection error per person");
    chart.yTitle = tr("Mean error (px)");
    std::vector<QPointF> p;
    std::vector<QString> l;
    std::map<int, double> means;
    for (const auto& f : results.framesets)
      for (const auto& person : f.people) {
        p.emplace_back(f.frameset, person.pose.meanErrorPx());
        l.push_back(tr("person %1").arg(person.person));
      }
    for (const auto& f : s.perFrameSet)
      if (f.people) means[f.frameset] = f.reprojectionErrorPx;
    addSeries(QString::fromStdString(fusedName), chartColor(1), p, l, means);
  }
  chart_->setData(std::move(chart));
}

}  // namespace mvreid
