#include "fusion_panel.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>

#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include "detection/detection_source.hpp"
#include "evaluation/fusion_comparison.hpp"
#include "evaluation/fusion_evaluation.hpp"
#include "pipeline/fusion_run.hpp"
#include "pipeline/fusion_run_files.hpp"
#include "tracking/tracking_options.hpp"
#include "widgets/adaptive_splitter.hpp"
#include "widgets/background_job.hpp"
#include "widgets/chart_view.hpp"
#include "widgets/fusion_runs.hpp"
#include "widgets/option_form.hpp"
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
  } catch (const Error& e) {
    out.error = optionErrorText(e, fusionRunOptionSet().infos());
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

  // Settings: every option of the run, from its one declaration (pipeline/fusion_run_options.hpp).
  auto* settings = new QWidget(this);
  auto* sl = new QVBoxLayout(settings);
  sl->setContentsMargins(0, 0, 0, 0);
  sl->setSpacing(2);
  FusionRunOptions defaults;
  // The shared PARSE model until the user chooses one.
  if (const auto shared = sharedDataRoot() / "models" / "PARSE_model.mat"; std::filesystem::exists(shared))
    defaults.model = shared;
  options_ = new OptionForm(fusionRunOptionSet().infos(), fusionRunOptionSet().values(defaults), settings);
  sl->addWidget(options_);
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
  auto* folderRow = new QHBoxLayout();
  folderRow->setContentsMargins(2, 0, 2, 0);
  folderRow->addWidget(new QLabel(tr("Save runs in"), settings));
  folderRow->addWidget(runsFolder_, 1);
  folderRow->addWidget(chooseFolder);
  sl->addLayout(folderRow);
  sl->addStretch(1);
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
  job_ = new BackgroundJob(this);
  connect(job_, &BackgroundJob::progressed, progress_, [this](qint64 done) { progress_->setValue(static_cast<int>(done)); });
  loadSettings();
  showRun(nullptr);
}

FusionPanel::~FusionPanel() { saveSettings(); }

void FusionPanel::loadSettings() {
  QSettings s;
  s.beginGroup(kSettingsGroup);
  options_->load(s);
}

void FusionPanel::saveSettings() const {
  QSettings s;
  s.beginGroup(kSettingsGroup);
  options_->save(s);
}

void FusionPanel::setRuns(FusionRuns* runs) {
  if (runs_) disconnect(runs_, nullptr, this, nullptr);
  runs_ = runs;
  if (runs_) connect(runs_, &FusionRuns::currentChanged, this, [this] { showRun(runs_->currentRun()); });
  showRun(runs_ ? runs_->currentRun() : nullptr);
}

void FusionPanel::setDataset(const Dataset* dataset, const Annotations* truth) {
  if (job_->running()) {
    job_->abandon();  // a run of the dataset before: its file keeps what it fused
    run_->setEnabled(true);
    cancel_->setEnabled(false);
  }
  dataset_ = dataset;
  truth_ = truth;
  // Imported detections are offered where the dataset has a source of them.
  std::vector<OptionChoice> sources;
  if (dataset_)
    for (const std::string& name : detectionSourceNames(*dataset_)) sources.push_back({name, name});
  std::vector<OptionChoice> detectors;
  for (const OptionChoice& c : fusionRunOptionSet().find("detector")->choices)
    if (c.value != "imported" || !sources.empty()) detectors.push_back(c);
  options_->setChoices("detector", detectors);
  options_->setChoices("source", sources);
  output_.reset();
  runsFolder_->clear();
  setStatus({});
  showRun(runs_ ? runs_->currentRun() : nullptr);
}

void FusionPanel::setMethod(FusionMethod method) {
  options_->setValues({{"method", std::string(fusionMethodName(method))}});
}

void FusionPanel::setSettingsVisible(bool on) { settingsButton_->setChecked(on); }

void FusionPanel::setRunsFolder(const QString& folder) { runsFolder_->setText(folder); }

QString FusionPanel::runsFolder() const {
  if (!runsFolder_->text().trimmed().isEmpty()) return runsFolder_->text().trimmed();
  return dataset_ ? QString::fromStdString(defaultFusionRunsFolder(dataset_->folder).string()) : QString();
}

FusionRunOptions FusionPanel::runOptions() const {
  FusionRunOptions r;
  fusionRunOptionSet().apply(r, options_->values());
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
  FusionRunOptions r;
  try {
    r = runOptions();
    checkFusionRunOptions(r);
  } catch (const Error& e) {
    setStatus(tr("Cannot run: %1").arg(optionErrorText(e, fusionRunOptionSet().infos())));
    return;
  }
  // The run's file, named after its start, method and detector, as results name them.
  const std::filesystem::path folder = runsFolder().toStdString();
  FusionResults named;
  named.options = r.fusion;
  named.floorPass = r.floorPass;
  named.detector = detectorName(r);
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    setStatus(tr("Cannot save runs in %1: %2").arg(runsFolder(), QString::fromStdString(ec.message())));
    return;
  }
  r.output = newFusionRunPath(folder, named, std::time(nullptr));
  started_ = r.framesets.size();
  progress_->setRange(0, static_cast<int>(r.framesets.size()));
  progress_->setValue(0);
  run_->setEnabled(false);
  cancel_->setEnabled(true);
  setStatus(tr("Running on %n frame-set(s)...", nullptr, static_cast<int>(r.framesets.size())));
  // The worker sees copies, so the GUI may change the annotations meanwhile.
  auto dataset = std::make_shared<Dataset>(*dataset_);
  auto truth = std::make_shared<Annotations>(*truth_);
  job_->run<FusionRunOutput>(
      [dataset, truth, r](const Progress& progress) { return runFusion(*dataset, *truth, r, progress); },
      [this](JobOutcome<FusionRunOutput> done) {
        // runFusion says its errors in its output; anything else it threw says itself.
        output_ = done.result ? std::move(*done.result) : FusionRunOutput{};
        if (!done.result) output_->error = done.message();
        runFinished();
      });
}

bool FusionPanel::running() const { return job_->running(); }

void FusionPanel::cancel() { job_->cancel(); }

void FusionPanel::waitForRun() { job_->wait(); }

void FusionPanel::runFinished() {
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
