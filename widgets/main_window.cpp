#include "main_window.hpp"

#include <filesystem>

#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QScreen>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>

#include "calibration/calibration_io.hpp"
#include "widgets/annotation_controller.hpp"
#include "widgets/annotation_history_view.hpp"
#include "widgets/annotation_panel.hpp"
#include "widgets/annotation_session.hpp"
#include "widgets/candidate_source.hpp"
#include "widgets/dock_layout.hpp"
#include "widgets/frameset_browser.hpp"
#include "widgets/fusion_panel.hpp"
#include "widgets/fusion_runs.hpp"
#include "widgets/help_menu.hpp"
#include "widgets/matching_panel.hpp"
#include "widgets/frameset_images.hpp"
#include "widgets/run_comparison_panel.hpp"
#include "widgets/runs_panel.hpp"
#include "widgets/view_grid.hpp"
#include "widgets/scene_view.hpp"
#include "widgets/studio_paths.hpp"

namespace mvreid {

namespace {

constexpr int kMaxRecent = 8;

}  // namespace

MainWindow::MainWindow(QWidget* parent, bool restoreLayout) : QMainWindow(parent) {
  setObjectName("MainWindow");
  setWindowTitle(tr("mvreid studio"));
  setDockNestingEnabled(true);
  session_ = new AnnotationSession(this);
  images_ = new FrameSetImages(session_, views_, this);
  candidates_ = new CandidateSource(this);
  connect(candidates_, &CandidateSource::ready, this, [this](int fs) {
    if (fs == frameset_) refreshOverlays();
  });
  connect(images_, &FrameSetImages::problem, this, [this](const QString& m) { statusBar()->showMessage(m); });
  connect(session_, &AnnotationSession::changed, this, [this](int fs) {
    if (fs == frameset_) refreshOverlays();
    refreshStates();
  });
  connect(session_, &AnnotationSession::located, this, &MainWindow::followTool);
  connect(session_, &AnnotationSession::personsChanged, this, &MainWindow::refreshOverlays);
  connect(session_, &AnnotationSession::stateChanged, this, &MainWindow::refreshStatus);
  // Every annotation event of the views and the Edit menu goes to the tool through it.
  annotation_ = new AnnotationController(session_, [this] { return overlayInput(); }, this);
  connect(annotation_, &AnnotationController::message, this, [this](const QString& m, int ms) { statusBar()->showMessage(m, ms); });
  connect(annotation_, &AnnotationController::refreshRequested, this, &MainWindow::refreshOverlays);
  connect(session_, &AnnotationSession::saved, this,
          [this](const QString& path) { statusBar()->showMessage(tr("Saved %1").arg(path), 2000); });
  connect(session_, &AnnotationSession::saveFailed, this,
          [this](const QString& message) { statusBar()->showMessage(tr("Autosave failed: %1").arg(message)); });

  viewsPanel_ = new ViewGrid(this);
  setCentralWidget(viewsPanel_);
  runs_ = new FusionRuns(this);
  connect(runs_, &FusionRuns::currentChanged, this, &MainWindow::showCurrentRun);

  createDocks();
  createActions();

  statusFrameSet_ = new QLabel(this);
  statusCamera_ = new QLabel(this);
  statusTool_ = new QLabel(this);
  statusBar()->addPermanentWidget(statusFrameSet_);
  statusBar()->addPermanentWidget(statusCamera_);
  statusBar()->addPermanentWidget(statusTool_);

  // Most of the screen the first time; the saved geometry afterwards.
  const QRect screen = QGuiApplication::primaryScreen() ? QGuiApplication::primaryScreen()->availableGeometry() : QRect(0, 0, 1280, 800);
  resize(std::max(800, screen.width() * 9 / 10), std::max(600, screen.height() * 9 / 10));
  if (restoreLayout) {
    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    docks_->setRestored(restoreState(settings.value("window/state").toByteArray()));
  }
  refreshStatus();
}

MainWindow::~MainWindow() {
  if (session_->hasUnsavedChanges()) session_->saveNow();
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  docks_->unelideTabs();
  if (!docks_->proportioned()) docks_->applyDefaultProportions();
}

void MainWindow::resetLayout() {
  setViewsOnly(false);
  docks_->arrange();
  docks_->applyDefaultProportions();
}

void MainWindow::setViewsOnly(bool on) {
  docks_->setViewsOnly(on);
  if (viewsOnlyAction_ && viewsOnlyAction_->isChecked() != on) viewsOnlyAction_->setChecked(on);
}

bool MainWindow::viewsOnly() const { return docks_->viewsOnly(); }

QDockWidget* MainWindow::dock(const QString& panel) const { return docks_->dock(panel); }

void MainWindow::closeEvent(QCloseEvent* event) {
  if (session_->hasUnsavedChanges()) session_->saveNow();
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", docks_->state());
  QMainWindow::closeEvent(event);
}

void MainWindow::createDocks() {
  // Placed by arrange().
  docks_ = new DockLayout(this);
  auto addDock = [this](const QString& key, const QString& title, QWidget* widget) { docks_->add(key, title, widget); };
  browser_ = new FrameSetBrowser(this);
  browser_->setObjectName("browser");
  connect(browser_, &FrameSetBrowser::currentFrameSetChanged, this, &MainWindow::setCurrentFrameSet);
  addDock("browser", tr("Frame-sets"), browser_);

  scene_ = new SceneView(this);
  scene_->setObjectName("scene");
  connect(scene_, &SceneView::cameraClicked, this, &MainWindow::setCurrentCamera);
  addDock("scene", tr("3D scene"), scene_);

  annotationPanel_ = new AnnotationPanel(session_, this);
  annotation_->setPanel(annotationPanel_);
  annotationPanel_->setObjectName("annotation");
  connect(annotationPanel_, &AnnotationPanel::message, this, [this](const QString& m) { statusBar()->showMessage(m, 5000); });
  // Scrolled rather than squeezed when the dock is short.
  auto* annotationScroll = new QScrollArea(this);
  annotationScroll->setWidget(annotationPanel_);
  annotationScroll->setWidgetResizable(true);
  annotationScroll->setFrameShape(QFrame::NoFrame);
  addDock("annotation", tr("Annotation"), annotationScroll);

  fusion_ = new FusionPanel(this);
  fusion_->setObjectName("fusion");
  fusion_->setSelectionProvider([this] { return browser_->selectedFrameSets(); });
  connect(fusion_, &FusionPanel::frameSetActivated, this, &MainWindow::setCurrentFrameSet);
  fusion_->setRuns(runs_);
  connect(fusion_, &FusionPanel::finished, this, [this] {
    const auto& out = fusion_->output();
    if (out && out->error.isEmpty() && !out->cancelled) statusBar()->showMessage(tr("Saved the run in %1").arg(out->path), 8000);
  });
  addDock("fusion", tr("Fusion"), fusion_);

  runsPanel_ = new RunsPanel(runs_, this);
  runsPanel_->setObjectName("runs");
  addDock("runs", tr("Runs"), runsPanel_);
  comparison_ = new RunComparisonPanel(runs_, this);
  comparison_->setObjectName("compare");
  connect(comparison_, &RunComparisonPanel::frameSetActivated, this, &MainWindow::setCurrentFrameSet);
  addDock("compare", tr("Compare runs"), comparison_);
  connect(runsPanel_, &RunsPanel::compareRequested, this, [this](int a, int b) {
    comparison_->compare(a, b);
    showPanel("compare");
  });

  matching_ = new MatchingPanel(this);
  matching_->setObjectName("matching");
  connect(matching_, &MatchingPanel::frameSetActivated, this, &MainWindow::setCurrentFrameSet);
  matching_->setRuns(runs_);
  addDock("matching", tr("Matching"), matching_);

  historyView_ = new AnnotationHistoryView(session_, this);
  historyView_->setObjectName("history");
  addDock("history", tr("History"), historyView_);
  docks_->arrange();
}

void MainWindow::showCurrentRun() {
  // Everything that shows a run shows the current one: overlays, 3D scene, states.
  const FusionRunEntry* run = runs_->currentRun();
  scene_->setPeopleFloor(run ? run->summary.floor : std::nullopt);
  if (dataset_) {
    if (frameset_ >= 0) refreshFrameSet();
    refreshStates();
  }
}

bool MainWindow::openResults(const QString& path, QString* error) {
  QString why;
  if (!runs_->open(path, &why)) {
    statusBar()->showMessage(why);
    if (error) *error = why;
    return false;
  }
  statusBar()->showMessage(tr("Opened results %1").arg(path), 5000);
  return true;
}

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* openDs = file->addAction(tr("&Open dataset..."));
  openDs->setShortcut(QKeySequence::Open);
  connect(openDs, &QAction::triggered, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open dataset folder"));
    if (!dir.isEmpty()) {
      QString error;
      if (!openDataset(dir, &error)) QMessageBox::warning(this, tr("Cannot open dataset"), error);
    }
  });
  QAction* openCal = file->addAction(tr("Open &calibration..."));
  connect(openCal, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open calibration"), QString(),
                                                      tr("Calibrations (*.json *.yaml *.yml *.txt);;All files (*)"));
    if (!path.isEmpty()) {
      QString error;
      if (!openCalibration(path, {}, &error)) QMessageBox::warning(this, tr("Cannot open calibration"), error);
    }
  });
  recentMenu_ = file->addMenu(tr("Recent datasets"));
  updateRecentMenu();
  QAction* openRes = file->addAction(tr("Open &results..."));
  openRes->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  auto openResultsDialog = [this] {
    if (!dataset_) {
      QMessageBox::information(this, tr("Open results"), tr("Open the dataset the results belong to first."));
      return;
    }
    const QStringList files = QFileDialog::getOpenFileNames(this, tr("Open fusion results"), QString::fromStdString(dataset_->folder.string()),
                                                            tr("Fusion results (*.json);;All files (*)"));
    for (const QString& f : files) {
      QString error;
      if (!openResults(f, &error)) QMessageBox::warning(this, tr("Cannot open results"), error);
    }
  };
  connect(openRes, &QAction::triggered, this, openResultsDialog);
  connect(runsPanel_, &RunsPanel::openRequested, this, openResultsDialog);
  QAction* saveRes = file->addAction(tr("Save results &as..."));
  saveRes->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  auto saveResultsDialog = [this] {
    const FusionRunEntry* run = runs_->currentRun();
    if (!run) {
      statusBar()->showMessage(tr("No fusion run to save"), 3000);
      return;
    }
    const QString f = QFileDialog::getSaveFileName(this, tr("Save fusion results"), run->path, tr("Fusion results (*.json)"));
    QString error;
    if (f.isEmpty()) return;
    if (runs_->saveAs(runs_->current(), f, &error)) statusBar()->showMessage(tr("Saved %1").arg(f), 3000);
    else QMessageBox::warning(this, tr("Cannot save results"), error);
  };
  connect(saveRes, &QAction::triggered, this, saveResultsDialog);
  connect(runsPanel_, &RunsPanel::saveRequested, this, saveResultsDialog);
  file->addSeparator();
  QAction* save = file->addAction(tr("&Save annotations"));
  save->setShortcut(QKeySequence::Save);
  connect(save, &QAction::triggered, this, [this] { session_->saveNow(); });
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  annotation_->addEditActions(menuBar()->addMenu(tr("&Edit")), this);

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  for (const auto& [key, dock] : docks_->docks()) {
    viewMenu_->addAction(dock->toggleViewAction());
  }
  viewMenu_->addSeparator();
  const QStringList overlayNames{tr("Best detection (PBD)"), tr("Fused skeleton"), tr("All candidates"), tr("Ground truth")};
  for (int k = 0; k < static_cast<int>(OverlayKind::Count); ++k) {
    QAction* a = viewMenu_->addAction(overlayNames[k]);
    a->setCheckable(true);
    a->setChecked(k != static_cast<int>(OverlayKind::Candidates));
    connect(a, &QAction::toggled, this, [this, k](bool on) {
      for (auto* v : views_) v->setOverlayVisible(static_cast<OverlayKind>(k), on);
      // Candidates are only computed while they are shown.
      if (k == static_cast<int>(OverlayKind::Candidates) || k == static_cast<int>(OverlayKind::Fused)) refreshOverlays();
    });
    overlayActions_.push_back(a);
  }
  viewMenu_->addSeparator();
  QAction* fit = viewMenu_->addAction(tr("&Fit views"));
  fit->setShortcut(QKeySequence(Qt::Key_F));
  connect(fit, &QAction::triggered, this, [this] {
    for (auto* v : views_) v->fit();
  });
  QAction* reset = viewMenu_->addAction(tr("&Reset 3D view"));
  reset->setShortcut(QKeySequence(Qt::Key_Home));
  connect(reset, &QAction::triggered, scene_, &SceneView::resetView);
  QAction* next = viewMenu_->addAction(tr("&Next frame-set"));
  next->setShortcuts({QKeySequence(Qt::Key_PageDown), QKeySequence(Qt::Key_Right)});
  connect(next, &QAction::triggered, this, [this] { browser_->step(1); });
  QAction* prev = viewMenu_->addAction(tr("&Previous frame-set"));
  prev->setShortcuts({QKeySequence(Qt::Key_PageUp), QKeySequence(Qt::Key_Left)});
  connect(prev, &QAction::triggered, this, [this] { browser_->step(-1); });
  QAction* play = viewMenu_->addAction(tr("&Play / pause"));
  play->setShortcut(QKeySequence(Qt::Key_Space));
  connect(play, &QAction::triggered, this, [this] { browser_->setPlaying(!browser_->playing()); });
  viewMenu_->addSeparator();
  QAction* maximise = viewMenu_->addAction(tr("Ma&ximise the current view"));
  maximise->setShortcut(QKeySequence(Qt::Key_Z));
  connect(maximise, &QAction::triggered, this, [this] { viewsPanel_->toggleMaximised(session_->tool().camera()); });
  viewsOnlyAction_ = viewMenu_->addAction(tr("&Views only"));
  viewsOnlyAction_->setCheckable(true);
  viewsOnlyAction_->setShortcut(QKeySequence(Qt::Key_F11));
  connect(viewsOnlyAction_, &QAction::toggled, this, &MainWindow::setViewsOnly);
  QAction* resetLay = viewMenu_->addAction(tr("Reset &layout"));
  connect(resetLay, &QAction::triggered, this, &MainWindow::resetLayout);
  QAction* incomplete = viewMenu_->addAction(tr("Next &incomplete frame-set"));
  incomplete->setShortcut(QKeySequence(Qt::Key_N));
  connect(incomplete, &QAction::triggered, this, [this] {
    if (const auto next = session_->tool().nextIncomplete(frameset_)) {
      setCurrentFrameSet(*next);
    } else {
      statusBar()->showMessage(tr("Every other frame-set is complete"), 3000);
    }
  });
  initialsAction_ = viewMenu_->addAction(tr("Joint &initials"));
  initialsAction_->setCheckable(true);
  initialsAction_->setShortcut(QKeySequence(Qt::Key_J));
  initialsAction_->setToolTip(tr("Write each annotated joint's initials beside it (always shown under the mouse)"));
  connect(initialsAction_, &QAction::toggled, this, [this](bool on) {
    for (auto* v : views_) v->setShowInitials(on);
  });

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->setObjectName("runMenu");
  QAction* fuse = run->addAction(tr("&Fusion on selected frame-sets"));
  fuse->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  connect(fuse, &QAction::triggered, this, [this] {
    showPanel("fusion");
    fusion_->start();
  });
  QAction* match = run->addAction(tr("&Matching"));
  match->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
  connect(match, &QAction::triggered, this, [this] {
    showPanel("matching");
    matching_->start();
  });
  QAction* stop = run->addAction(tr("&Cancel"));
  stop->setShortcut(QKeySequence(Qt::Key_Escape));
  connect(stop, &QAction::triggered, fusion_, &FusionPanel::cancel);

  HelpMenu::addTo(menuBar(), this);
}

QStringList MainWindow::recentDatasets() { return QSettings().value("recent/datasets").toStringList(); }

void MainWindow::rememberDataset(const QString& folder) {
  QStringList list = recentDatasets();
  list.removeAll(folder);
  list.prepend(folder);
  while (list.size() > kMaxRecent) list.removeLast();
  QSettings().setValue("recent/datasets", list);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  recentMenu_->clear();
  for (const QString& folder : recentDatasets()) {
    QAction* a = recentMenu_->addAction(folder);
    connect(a, &QAction::triggered, this, [this, folder] {
      QString error;
      if (!openDataset(folder, &error)) QMessageBox::warning(this, tr("Cannot open dataset"), error);
    });
  }
  recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

void MainWindow::showRig(const Rig& rig, const QString& title) {
  rig_ = rig;
  scene_->setRig(rig_);
  setWindowTitle(tr("%1 - mvreid studio").arg(title));
  rebuildViews();
  refreshStatus();
}

// The reason in the status bar and for the caller (the dialog or a test); the state is kept.
bool MainWindow::openFailed(const std::exception& e, QString* error) {
  const QString message = QString::fromStdString(e.what());
  statusBar()->showMessage(message);
  if (error) *error = message;
  return false;
}

bool MainWindow::openCalibration(const QString& path, const std::vector<std::string>& cameras, QString* error) {
  try {
    CalibrationReadOptions options;
    options.cameras = cameras;
    const Rig rig = readRig(std::filesystem::path(path.toStdString()), options);
    session_->close();
    dataset_.reset();
    truth_ = {};
    frameset_ = -1;
    browser_->setDataset(nullptr);
    runs_->setDataset(nullptr);
    fusion_->setDataset(nullptr, nullptr);
    matching_->setDataset(nullptr, nullptr);
    comparison_->setAnnotations(nullptr);
    images_->setDataset(nullptr);
    showRig(rig, QFileInfo(path).fileName());
    statusBar()->showMessage(tr("Opened calibration %1").arg(path), 5000);
    return true;
  } catch (const std::exception& e) {
    return openFailed(e, error);
  }
}

bool MainWindow::openDataset(const QString& folder, QString* error) {
  try {
    const std::filesystem::path dir(folder.toStdString());
    DatasetLoadOptions options;
    // A missing image is a placeholder with a warning, not a refused dataset; the cache
    // decodes (and checks) each image when it is shown.
    options.checkImages = false;
    options.checkImageSizes = false;
    auto ds = std::make_unique<Dataset>(loadDataset(dir, options));
    Annotations annotations;
    if (std::filesystem::exists(dir / kAnnotationsFileName)) annotations = loadAnnotations(dir / kAnnotationsFileName);
    GroundTruth3D truth;
    if (std::filesystem::exists(dir / kGroundTruthFileName)) truth = loadGroundTruth3D(dir / kGroundTruthFileName);

    // The tool's moves are followed once everything below shows the new dataset.
    opening_ = true;
    struct Opened {
      bool& flag;
      ~Opened() { flag = false; }
    } opened{opening_};
    session_->close();
    images_->setDataset(nullptr);
    runs_->setDataset(nullptr);  // the old runs go before the old dataset
    dataset_ = std::move(ds);
    truth_ = std::move(truth);
    candidates_->clear();
    session_->open(dataset_.get(), std::move(annotations), dir / kAnnotationsFileName);
    images_->setDataset(dataset_.get());

    // The synthetic label goes wherever the dataset is named.
    const QString label = dataset_->isSynthetic() ? QStringLiteral(" (") + QString::fromStdString(dataset_->synthetic) + ')' : QString();
    showRig(dataset_->rig, QString::fromStdString(dataset_->name.empty() ? dir.filename().string() : dataset_->name) + label);
    browser_->setDataset(dataset_.get());
    fusion_->setDataset(dataset_.get(), &session_->annotations());
    matching_->setDataset(dataset_.get(), &session_->annotations());
    comparison_->setAnnotations(&session_->annotations());
    frameset_ = -1;
    QStringList skipped;
    runs_->setDataset(dataset_.get(), &skipped);  // its runs/ folder
    refreshStates();
    if (!dataset_->framesets.empty()) {
      browser_->setCurrentFrameSet(dataset_->framesets.front().index);
      setCurrentFrameSet(dataset_->framesets.front().index);
    }
    rememberDataset(QFileInfo(folder).absoluteFilePath());
    QStringList problems;
    if (const auto& missing = images_->problems(); !missing.empty())
      problems << tr("%n image(s) missing, first: %1", nullptr, static_cast<int>(missing.size())).arg(missing.begin()->first);
    if (!skipped.isEmpty())
      problems << tr("skipped %n run file(s): %1", nullptr, static_cast<int>(skipped.size())).arg(skipped.join(QStringLiteral("; ")));
    if (problems.isEmpty()) statusBar()->showMessage(tr("Opened dataset %1").arg(folder + label), 5000);
    else statusBar()->showMessage(tr("Opened dataset %1; %2").arg(folder + label, problems.join(QStringLiteral("; "))));
    return true;
  } catch (const std::exception& e) {
    return openFailed(e, error);
  }
}

bool MainWindow::openDemo(const QString& folder, QString* error) {
  const std::filesystem::path dir(folder.toStdString());
  if (!folder.isEmpty() && std::filesystem::exists(dir / kDatasetFileName)) {
    return openDataset(folder, error);
  }
  const auto panoptic = panopticDemoCalibration();
  if (!std::filesystem::exists(panoptic)) {
    const QString message = tr("No demo dataset in %1 and no Panoptic demo calibration at %2")
                                .arg(folder, QString::fromStdString(panoptic.string()));
    statusBar()->showMessage(message);
    if (error) *error = message;
    return false;
  }
  return openCalibration(QString::fromStdString(panoptic.string()), panopticDemoCameras(), error);
}

CameraView* MainWindow::cameraView(std::size_t camera) const { return camera < views_.size() ? views_[camera] : nullptr; }

void MainWindow::rebuildViews() {
  views_.clear();
  const int n = static_cast<int>(rig_.cameras.size());
  for (int i = 0; i < n; ++i) {
    const Camera& cam = rig_.cameras[static_cast<std::size_t>(i)];
    auto* v = new CameraView(i, QString::fromStdString(cam.id), viewsPanel_);
    v->setObjectName(QString("view_%1").arg(QString::fromStdString(cam.id)));
    v->setImageSize(QSize(cam.width, cam.height));
    for (int k = 0; k < static_cast<int>(OverlayKind::Count); ++k) {
      v->setOverlayVisible(static_cast<OverlayKind>(k), overlayActions_[static_cast<std::size_t>(k)]->isChecked());
    }
    v->setShowInitials(initialsAction_->isChecked());
    connect(v, &CameraView::activated, this, &MainWindow::setCurrentCamera);
    connect(v, &CameraView::enlargeRequested, viewsPanel_, &ViewGrid::toggleMaximised);
    // Keys act on the view under the mouse.
    connect(v, &CameraView::hovered, this, &MainWindow::setCurrentCamera);
    views_.push_back(v);
  }
  viewsPanel_->setViews(views_);
  annotation_->setViews(views_);
  const int camera = std::min(session_->tool().camera(), std::max(0, n - 1));
  session_->update([camera](AnnotationTool& t) { t.setCamera(camera); });
  for (auto* v : views_) v->setSelected(v->cameraIndex() == camera);
}

void MainWindow::setCurrentFrameSet(int index) {
  if (!dataset_ || index == frameset_ || !dataset_->findFrameSet(index)) return;
  annotation_->flushClicks();
  frameset_ = index;
  session_->update([index](AnnotationTool& t) { t.setFrameSet(index); });
  for (auto* v : views_) v->clearPickedOverlay();
  browser_->setCurrentFrameSet(index);
  refreshFrameSet();
}

void MainWindow::refreshFrameSet() {
  images_->show(frameset_);
  scene_->setSkeletons(frameSetSceneSkeletons(overlayInput(), truth_));
  refreshOverlays();
  refreshStatus();
}

void MainWindow::waitForImages() { images_->waitForIdle(); }

FrameSetOverlayInput MainWindow::overlayInput() const {
  FrameSetOverlayInput in;
  in.dataset = dataset_.get();
  in.annotations = &session_->annotations();
  in.frameset = frameset_;
  in.person = session_->tool().person();
  const FusionRunEntry* run = runs_->currentRun();
  in.run = run ? &run->results : nullptr;
  in.proposals = session_->tool().proposals();
  return in;
}

void MainWindow::refreshOverlays() {
  if (!dataset_ || frameset_ < 0 || opening_) return;
  FrameSetOverlayInput in = overlayInput();
  // Candidates are computed only while they are shown.
  std::optional<std::vector<ViewCandidateSet>> candidates;
  if (overlayActions_[static_cast<std::size_t>(OverlayKind::Candidates)]->isChecked())
    candidates = candidates_->candidates(*dataset_, *in.annotations, frameset_, fusion_->runOptions().detectorSpec());
  if (candidates) in.candidates = &*candidates;
  const std::vector<ViewOverlays> overlays = frameSetOverlays(in);
  for (std::size_t c = 0; c < views_.size() && c < overlays.size(); ++c) views_[c]->showOverlays(overlays[c]);
}

void MainWindow::refreshStates() {
  if (!dataset_) return;
  std::map<int, FrameSetState> states;
  for (const auto& [index, progress] : session_->tool().progress()) states[index].annotation = progress;
  if (const FusionRunEntry* run = runs_->currentRun()) {
    for (const auto& record : run->results.framesets) states[record.frameset].fused = true;
  }
  browser_->setStates(states);
}

void MainWindow::refreshStatus() {
  if (!statusFrameSet_) return;
  const AnnotationTool& tool = session_->tool();
  statusFrameSet_->setText(frameset_ >= 0 ? tr("Frame-set %1").arg(frameset_) : tr("No frame-set"));
  const int camera = tool.camera();
  statusCamera_->setText(camera >= 0 && camera < static_cast<int>(rig_.cameras.size())
                             ? tr("Camera %1").arg(QString::fromStdString(rig_.cameras[static_cast<std::size_t>(camera)].id))
                             : QString());
  if (!dataset_) {
    statusTool_->setText(tr("View"));
  } else if (!tool.personListed()) {
    statusTool_->setText(tr("Add a person to annotate (P)"));
  } else {
    statusTool_->setText(tr("Mark %1 of %2").arg(QCoreApplication::translate("joints", jointLabel(tool.armedJoint()).data()),
                                                 QString::fromStdString(tool.person())));
  }
}

void MainWindow::followTool() {
  const AnnotationTool& tool = session_->tool();
  if (!dataset_ || opening_) return;
  if (tool.frameset() != frameset_ && dataset_->findFrameSet(tool.frameset())) setCurrentFrameSet(tool.frameset());
  const int camera = tool.camera();
  for (auto* v : views_) v->setSelected(v->cameraIndex() == camera);
  if (camera >= 0 && scene_->scene().selectedCamera() != camera) scene_->setSelectedCamera(camera);
  refreshOverlays();
  refreshStatus();
}

void MainWindow::setCurrentCamera(int camera) {
  if (camera < 0 || camera >= static_cast<int>(views_.size()) || camera == session_->tool().camera()) return;
  session_->update([camera](AnnotationTool& t) { t.setCamera(camera); });
}

int MainWindow::currentCamera() const { return session_->tool().camera(); }

void MainWindow::setCurrentPerson(const std::string& person) {
  session_->update([&](AnnotationTool& t) { t.setPerson(person); });
}

const std::string& MainWindow::currentPerson() const { return session_->tool().person(); }

void MainWindow::armJoint(int joint) {
  session_->update([joint](AnnotationTool& t) { t.armJoint(joint); });
}

int MainWindow::armedJoint() const { return session_->tool().armedJoint(); }

void MainWindow::setSequenceMode(bool on) {
  session_->update([on](AnnotationTool& t) { t.setSequenceMode(on); });
}

bool MainWindow::assignIdentity(const std::string& person, bool everyView, QString* error) {
  return annotation_->assignIdentity(person, everyView, error);
}

QStringList MainWindow::panelNames() {
  return {QStringLiteral("views"),  QStringLiteral("scene"),   QStringLiteral("browser"), QStringLiteral("annotation"),
          QStringLiteral("fusion"), QStringLiteral("runs"),    QStringLiteral("compare"), QStringLiteral("matching")};
}

void MainWindow::showPanel(const QString& panel, bool enlarge) {
  if (QDockWidget* d = docks_->dock(panel)) {
    d->show();
    d->raise();
    // Screenshots of a result panel: give its column most of the window's width.
    if (enlarge && !docks_->proportioned()) docks_->applyDefaultProportions();  // not later, over this
    if (enlarge && dockWidgetArea(d) == Qt::RightDockWidgetArea) resizeDocks({d}, {width() * 3 / 5}, Qt::Horizontal);
  }
}

QImage MainWindow::screenshot(const QString& panel) {
  if (panel.isEmpty()) return grab().toImage();
  if (panel == QLatin1String("scene")) return scene_->grabFramebuffer();
  if (panel == QLatin1String("views")) return viewsPanel_->grab().toImage();
  if (QDockWidget* d = docks_->dock(panel)) return d->widget()->grab().toImage();
  return {};
}

}  // namespace mvreid
