#include "fusion_panel.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QValueAxis>
#include <QVBoxLayout>
#include <QtConcurrent>

#include "dataset/detection_source.hpp"
#include "dataset/simulated_detector.hpp"
#include "fusion/fusion_evaluation.hpp"
#include "pipeline/fusion_run.hpp"

namespace mvreid {

FusionRunOutput runFusion(const Dataset& dataset, const Annotations& truth, const FusionRunOptions& options,
                          const Progress& progress) {
  FusionRunOutput out;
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
  auto* form = new QFormLayout();
  method_ = new QComboBox(this);
  method_->addItem(tr("Best detections"), QStringLiteral("best"));
  method_->addItem(tr("Parts-cluster centroids"), QStringLiteral("centroid"));
  method_->addItem(tr("Minimum reprojection error (MRE)"), QStringLiteral("mre"));
  method_->setCurrentIndex(2);
  k_ = new QSpinBox(this);
  k_->setRange(1, 50);
  k_->setValue(10);
  flip_ = new QCheckBox(tr("Flip-aware (also try left/right exchanged)"), this);
  robust_ = new QCheckBox(tr("Robust (drop a dominating view)"), this);
  robustJoints_ = new QCheckBox(tr("Robust joints (per joint, drop a dominating view)"), this);
  robustJoints_->setObjectName(QStringLiteral("robustJoints"));
  detector_ = new QComboBox(this);
  detector_->setObjectName(QStringLiteral("detector"));
  // Item data: "simulated", "pbd", or an imported source's name (added by setDataset).
  detector_->addItem(tr("Simulated (from the annotations)"), QStringLiteral("simulated"));
  detector_->addItem(tr("Parts-based detector (PBD)"), QStringLiteral("pbd"));
  model_ = new QLineEdit(this);
  model_->setPlaceholderText(tr("PARSE_model.mat"));
  model_->setEnabled(false);
  auto* browse = new QPushButton(tr("Browse..."), this);
  browse->setEnabled(false);
  // The detector's options, as `mvreid fuse --detector pbd` takes them.
  const DetectOptions pbd = defaultFusionDetectOptions();
  auto sizeBox = [this](const char* name, double value) {
    auto* box = new QSpinBox(this);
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
  nms_ = new QDoubleSpinBox(this);
  nms_->setObjectName(QStringLiteral("nmsOverlap"));
  nms_->setRange(0.0, 1.0);
  nms_->setSingleStep(0.05);
  nms_->setSpecialValueText(tr("off"));
  nms_->setValue(pbd.nms ? pbd.nmsOverlap : 0.0);
  nms_->setToolTip(tr("Non-maximum suppression overlap (the original uses 0.1); off keeps the candidates around "
                      "each person for grouping"));
  nms_->setEnabled(false);
  pbdCandidates_ = new QSpinBox(this);
  pbdCandidates_->setObjectName(QStringLiteral("pbdCandidates"));
  pbdCandidates_->setRange(1, 2000);
  pbdCandidates_->setValue(pbd.topK);
  pbdCandidates_->setEnabled(false);
  connect(detector_, &QComboBox::currentIndexChanged, this, [this, browse](int i) {
    for (QWidget* w : std::initializer_list<QWidget*>{model_, browse, detectWidth_, detectHeight_, nms_, pbdCandidates_})
      w->setEnabled(i == 1);
  });
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Parts model"), QString(), tr("MATLAB models (*.mat)"));
    if (!f.isEmpty()) model_->setText(f);
  });
  auto* modelRow = new QHBoxLayout();
  modelRow->addWidget(model_);
  modelRow->addWidget(browse);
  form->addRow(tr("Method"), method_);
  form->addRow(tr("Candidates per view (k)"), k_);
  form->addRow(QString(), flip_);
  form->addRow(QString(), robust_);
  form->addRow(QString(), robustJoints_);
  form->addRow(tr("Detector"), detector_);
  form->addRow(tr("Model"), modelRow);
  auto* sizeRow = new QHBoxLayout();
  sizeRow->addWidget(detectWidth_);
  sizeRow->addWidget(new QLabel(QStringLiteral("x"), this));
  sizeRow->addWidget(detectHeight_);
  form->addRow(tr("Detection size"), sizeRow);
  form->addRow(tr("NMS overlap"), nms_);
  form->addRow(tr("Detector candidates per view"), pbdCandidates_);
  layout->addLayout(form);

  auto* buttons = new QHBoxLayout();
  run_ = new QPushButton(tr("Run on selected frame-sets"), this);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setEnabled(false);
  progress_ = new QProgressBar(this);
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  buttons->addWidget(progress_, 1);
  layout->addLayout(buttons);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  layout->addWidget(summary_);

  auto* split = new QSplitter(Qt::Horizontal, this);
  table_ = new QTableWidget(this);
  table_->setColumnCount(4);
  table_->setHorizontalHeaderLabels({tr("Frame-set"), tr("Best detection (px)"), tr("Fused error (px)"), tr("MRE reprojection (px)")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) {
    emit frameSetActivated(table_->item(row, 0)->data(Qt::UserRole).toInt());
  });
  chart_ = new QChartView(this);
  chart_->setObjectName("fusionChart");
  chart_->setRenderHint(QPainter::Antialiasing);
  chart_->setMinimumHeight(140);
  split->addWidget(table_);
  split->addWidget(chart_);
  layout->addWidget(split, 1);

  connect(run_, &QPushButton::clicked, this, &FusionPanel::start);
  connect(cancel_, &QPushButton::clicked, this, &FusionPanel::cancel);
  connect(&watcher_, &QFutureWatcher<FusionRunOutput>::finished, this, [this] {
    output_ = watcher_.result();
    showOutput();
    emit finished();
  });
}

FusionPanel::~FusionPanel() {
  cancel();
  watcher_.waitForFinished();
}

void FusionPanel::setDataset(const Dataset* dataset, const Annotations* truth) {
  cancel();
  watcher_.waitForFinished();
  dataset_ = dataset;
  truth_ = truth;
  // Imported detections of this dataset, one entry per source, after PBD and simulated.
  const QString current = detector_->currentData().toString();
  while (detector_->count() > 2) detector_->removeItem(2);
  if (dataset_)
    for (const std::string& name : detectionSourceNames(*dataset_))
      detector_->addItem(tr("Imported: %1").arg(QString::fromStdString(name)), QString::fromStdString(name));
  detector_->setCurrentIndex(std::max(0, detector_->findData(current)));
  output_.reset();
  table_->setRowCount(0);
  chart_->setChart(new QChart());
  summary_->clear();
}

void FusionPanel::setMethod(FusionMethod method) {
  const int i = method_->findData(QString::fromUtf8(fusionMethodName(method).data()));
  if (i >= 0) method_->setCurrentIndex(i);
}

FusionRunOptions FusionPanel::runOptions() const {
  FusionRunOptions r;
  FusionOptions& fusion = r.fusion.fusion;
  fusion.method = fusionMethodFromName(method_->currentData().toString().toStdString());
  fusion.k = k_->value();
  fusion.flipAware = flip_->isChecked();
  fusion.robust = robust_->isChecked();
  fusion.robustJoints = robustJoints_->isChecked();
  const int d = detector_->currentIndex();
  r.detector = d == 0 ? FusionDetector::Simulated : d == 1 ? FusionDetector::Pbd : FusionDetector::Imported;
  if (r.detector == FusionDetector::Imported) r.source = detector_->currentData().toString().toStdString();
  r.model = model_->text().toStdString();
  r.pbd.targetWidth = detectWidth_->value();
  r.pbd.targetHeight = detectHeight_->value();
  r.pbd.nms = nms_->value() > 0.0;
  if (r.pbd.nms) r.pbd.nmsOverlap = nms_->value();
  r.pbd.topK = pbdCandidates_->value();
  if (selection_) r.framesets = selection_();
  if (r.framesets.empty() && dataset_) {
    for (const auto& fs : dataset_->framesets) r.framesets.push_back(fs.index);
  }
  return r;
}

void FusionPanel::start() {
  if (!dataset_ || !truth_ || running()) return;
  const FusionRunOptions r = runOptions();
  if (r.detector == FusionDetector::Pbd && r.model.empty()) {
    summary_->setText(tr("The parts-based detector needs a model file."));
    return;
  }
  cancelFlag_ = std::make_shared<std::atomic<bool>>(false);
  progress_->setRange(0, static_cast<int>(r.framesets.size()));
  progress_->setValue(0);
  run_->setEnabled(false);
  cancel_->setEnabled(true);
  summary_->setText(tr("Running on %n frame-set(s)...", nullptr, static_cast<int>(r.framesets.size())));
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

void FusionPanel::showOutput() {
  run_->setEnabled(true);
  cancel_->setEnabled(false);
  if (!output_) return;
  if (output_->cancelled) {
    summary_->setText(tr("Cancelled."));
    return;
  }
  if (!output_->error.isEmpty()) {
    summary_->setText(tr("Failed: %1").arg(output_->error));
    return;
  }
  progress_->setValue(progress_->maximum());
  const PoseEvaluationReport& rep = output_->report;
  const std::string fusedName = fusionSeriesName(output_->results);
  // The single-camera baseline is the detector's best candidate: say which detector.
  const std::string& used = output_->results.detector;
  const QString detector = used == kSimulatedDetectorName ? tr("simulated")
                           : used == "pbd"                ? tr("PBD")
                                                          : QString::fromStdString(used);
  table_->setHorizontalHeaderItem(1, new QTableWidgetItem(tr("Best detection, %1 (px)").arg(detector)));
  // Per frame-set means of the per-picture series.
  struct Sums {
    double pbd = 0, fused = 0, mre = 0;
    int npbd = 0, nfused = 0, nmre = 0;
  };
  std::map<int, Sums> rows;
  auto seriesOf = [&](const std::string& name) -> const std::vector<double>* {
    auto it = rep.perPictureErrorPx.find(name);
    return it == rep.perPictureErrorPx.end() ? nullptr : &it->second;
  };
  const auto* pbd = seriesOf(kSingleCameraSeries);
  const auto* fused = seriesOf(fusedName);
  for (std::size_t i = 0; i < rep.pictures.size(); ++i) {
    Sums& s = rows[rep.pictures[i].frameset];
    if (pbd && i < pbd->size() && std::isfinite((*pbd)[i])) s.pbd += (*pbd)[i], ++s.npbd;
    if (fused && i < fused->size() && std::isfinite((*fused)[i])) s.fused += (*fused)[i], ++s.nfused;
    if (i < rep.reprojectionErrorPx.size() && std::isfinite(rep.reprojectionErrorPx[i])) s.mre += rep.reprojectionErrorPx[i], ++s.nmre;
  }
  table_->setRowCount(static_cast<int>(rows.size()));
  int r = 0;
  auto cell = [](double sum, int n) { return new QTableWidgetItem(n ? QString::number(sum / n, 'f', 1) : QStringLiteral("-")); };
  for (const auto& [fs, s] : rows) {
    auto* idx = new QTableWidgetItem(QString::number(fs));
    idx->setData(Qt::UserRole, fs);
    table_->setItem(r, 0, idx);
    table_->setItem(r, 1, cell(s.pbd, s.npbd));
    table_->setItem(r, 2, cell(s.fused, s.nfused));
    table_->setItem(r, 3, cell(s.mre, s.nmre));
    ++r;
  }

  auto* chart = new QChart();
  chart->setTitle(tr("Pose error per picture (eq. 4.1)"));
  auto addSeries = [&](const std::vector<double>* values, const QString& name, QColor color) {
    if (!values) return;
    auto* line = new QLineSeries(chart);
    line->setName(name);
    line->setColor(color);
    for (std::size_t i = 0; i < values->size(); ++i) {
      if (std::isfinite((*values)[i])) line->append(static_cast<double>(i + 1), (*values)[i]);
    }
    chart->addSeries(line);
  };
  addSeries(pbd, tr("Single-camera best detection (%1)").arg(detector), QColor(31, 119, 180));
  addSeries(fused, tr("Fused (%1)").arg(QString::fromStdString(fusedName)), QColor(214, 39, 40));
  if (!rep.reprojectionErrorPx.empty()) addSeries(&rep.reprojectionErrorPx, tr("MRE reprojection error"), QColor(44, 160, 44));
  chart->createDefaultAxes();
  if (!chart->axes(Qt::Horizontal).isEmpty()) chart->axes(Qt::Horizontal).first()->setTitleText(tr("Picture"));
  if (!chart->axes(Qt::Vertical).isEmpty()) chart->axes(Qt::Vertical).first()->setTitleText(tr("Error (px)"));
  QChart* old = chart_->chart();
  chart_->setChart(chart);
  delete old;

  const SeriesSummary* fs = rep.find(fusedName);
  const SeriesSummary* single = rep.find(kSingleCameraSeries);
  summary_->setText(tr("%1 pictures in %2 frame-set(s); mean pose error: single camera %3 px, fused %4 px")
                        .arg(rep.pictures.size())
                        .arg(output_->results.framesets.size())
                        .arg(single ? single->meanTotalErrorPx : 0.0, 0, 'f', 1)
                        .arg(fs ? fs->meanTotalErrorPx : 0.0, 0, 'f', 1));
}

}  // namespace mvreid
