#include "main_window.hpp"

#include <cmath>
#include <filesystem>

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QScreen>
#include <QHBoxLayout>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTabBar>
#include <QTimer>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <opencv2/core/version.hpp>
#include <pcl/pcl_config.h>
#include <vtkVersion.h>

#include "calibration/calibration_io.hpp"
#include "geometry/projection.hpp"
#include "widgets/annotation_history_view.hpp"
#include "widgets/annotation_panel.hpp"
#include "widgets/annotation_session.hpp"
#include "widgets/candidate_source.hpp"
#include "widgets/frameset_browser.hpp"
#include "widgets/fusion_panel.hpp"
#include "widgets/fusion_runs.hpp"
#include "widgets/matching_panel.hpp"
#include "fusion/fusion_evaluation.hpp"
#include "widgets/image_cache.hpp"
#include "widgets/run_comparison_panel.hpp"
#include "widgets/runs_panel.hpp"
#include "widgets/view_grid.hpp"
#include "widgets/scene_builder.hpp"
#include "widgets/scene_view.hpp"
#include "widgets/studio_paths.hpp"

namespace mvreid {

namespace {

QColor toQColor(scene::Rgb c) { return QColor(c.r, c.g, c.b); }

constexpr int kMaxRecent = 8;
constexpr double kDetectionRadiusPx = 30.0;  // §4.2.1's R

// The core's joint labels (skeleton.cpp), marked here so lupdate collects them; shown through
// QCoreApplication::translate("joints", jointLabel(j)).
[[maybe_unused]] constexpr const char* kJointLabelsForTranslation[] = {
    QT_TRANSLATE_NOOP("joints", "Head"),          QT_TRANSLATE_NOOP("joints", "Neck"),
    QT_TRANSLATE_NOOP("joints", "Right shoulder"), QT_TRANSLATE_NOOP("joints", "Right elbow"),
    QT_TRANSLATE_NOOP("joints", "Right wrist"),    QT_TRANSLATE_NOOP("joints", "Left shoulder"),
    QT_TRANSLATE_NOOP("joints", "Left elbow"),     QT_TRANSLATE_NOOP("joints", "Left wrist"),
    QT_TRANSLATE_NOOP("joints", "Right hip"),      QT_TRANSLATE_NOOP("joints", "Right knee"),
    QT_TRANSLATE_NOOP("joints", "Right ankle"),    QT_TRANSLATE_NOOP("joints", "Left hip"),
    QT_TRANSLATE_NOOP("joints", "Left knee"),      QT_TRANSLATE_NOOP("joints", "Left ankle"),
};

// The keys that act on the view under the mouse.
enum ViewKey { ClearJoint, ToggleVisibility, SwapLeftRight, AcceptProposal, AcceptViewProposals };

}  // namespace

MainWindow::MainWindow(QWidget* parent, bool restoreLayout) : QMainWindow(parent) {
  setObjectName("MainWindow");
  setWindowTitle(tr("mvreid studio"));
  setDockNestingEnabled(true);
  session_ = new AnnotationSession(this);
  images_ = new ImageCache(this);
  candidates_ = new CandidateSource(this);
  connect(candidates_, &CandidateSource::ready, this, [this](int fs) {
    if (fs == frameset_) refreshOverlays();
  });
  connect(images_, &ImageCache::imageReady, this, &MainWindow::onImageReady);
  connect(session_, &AnnotationSession::changed, this, [this](int fs) {
    if (fs == frameset_) refreshOverlays();
    refreshStates();
  });
  connect(session_, &AnnotationSession::located, this, &MainWindow::followTool);
  connect(session_, &AnnotationSession::personsChanged, this, &MainWindow::refreshOverlays);
  connect(session_, &AnnotationSession::stateChanged, this, [this] {
    for (auto* v : views_) {
      v->setArmedJoint(dataset_ ? session_->tool().armedJoint() : -1);
      if (!session_->tool().picked()) v->clearPickedOverlay();
    }
    if (undoAction_) {
      undoAction_->setEnabled(session_->tool().history().canUndo());
      redoAction_->setEnabled(session_->tool().history().canRedo());
    }
    refreshStatus();
  });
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
    layoutRestored_ = restoreState(settings.value("window/state").toByteArray());
  }
  refreshStatus();
}

MainWindow::~MainWindow() {
  if (session_->hasUnsavedChanges()) session_->saveNow();
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  unelideDockTabs();
  if (!layoutRestored_) applyDefaultProportions();
}

void MainWindow::applyDefaultProportions() {
  // Once the window has its size: the views get the middle, the panels a column beside them,
  // tabs above the frame-set list.
  layoutRestored_ = true;
  resizeDocks({docks_["fusion"]}, {std::min(width() / 2, std::max(460, width() * 3 / 10))}, Qt::Horizontal);
  const int h = centralWidget()->height();
  resizeDocks({docks_["fusion"], docks_["browser"]}, {h * 70 / 100, h * 30 / 100}, Qt::Vertical);
}

void MainWindow::arrangeDocks() {
  // Every panel a tab of one column on the right, the frame-set list (and the edit history)
  // below the tabs.
  const QStringList tabs{"fusion", "runs", "compare", "matching", "annotation", "scene"};
  for (const auto& [key, dock] : docks_) {
    dock->setFloating(false);
    removeDockWidget(dock);
  }
  addDockWidget(Qt::RightDockWidgetArea, docks_["fusion"]);
  for (int i = 1; i < tabs.size(); ++i) tabifyDockWidget(docks_["fusion"], docks_[tabs[i]]);
  addDockWidget(Qt::RightDockWidgetArea, docks_["browser"], Qt::Vertical);
  tabifyDockWidget(docks_["browser"], docks_["history"]);
  for (const auto& [key, dock] : docks_) dock->show();
  docks_["fusion"]->raise();
  docks_["browser"]->raise();
  unelideDockTabs();
}

void MainWindow::resetLayout() {
  if (viewsOnly_) {
    viewsOnly_ = false;
    if (viewsOnlyAction_) viewsOnlyAction_->setChecked(false);
  }
  arrangeDocks();
  applyDefaultProportions();
}

void MainWindow::setViewsOnly(bool on) {
  if (on == viewsOnly_) return;
  viewsOnly_ = on;
  if (on) {
    beforeViewsOnly_ = saveState();
    for (const auto& [key, dock] : docks_) dock->hide();
  } else {
    restoreState(beforeViewsOnly_);
  }
  if (viewsOnlyAction_ && viewsOnlyAction_->isChecked() != on) viewsOnlyAction_->setChecked(on);
}

void MainWindow::unelideDockTabs() {
  // Whole tab titles, scrolling when the column is too narrow for all of them.
  for (QTabBar* bar : findChildren<QTabBar*>()) {
    if (bar->parent() != this) continue;  // only the dock areas' own tab bars
    bar->setElideMode(Qt::ElideNone);
    bar->setUsesScrollButtons(true);
  }
}

QDockWidget* MainWindow::dock(const QString& panel) const {
  const auto it = docks_.find(panel);
  return it == docks_.end() ? nullptr : it->second;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (session_->hasUnsavedChanges()) session_->saveNow();
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", viewsOnly_ ? beforeViewsOnly_ : saveState());
  QMainWindow::closeEvent(event);
}

void MainWindow::createDocks() {
  // Placed by arrangeDocks.
  auto addDock = [this](const QString& key, const QString& title, QWidget* widget, Qt::DockWidgetArea) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName("dock_" + key);
    dock->setWidget(widget);
    connect(dock, &QDockWidget::dockLocationChanged, this, [this] { QTimer::singleShot(0, this, [this] { unelideDockTabs(); }); });
    docks_[key] = dock;
    return dock;
  };
  setTabPosition(Qt::RightDockWidgetArea, QTabWidget::North);
  // Tab bars come and go as docks move: keep their titles whole.
  connect(this, &QMainWindow::tabifiedDockWidgetActivated, this, [this] { unelideDockTabs(); });

  browser_ = new FrameSetBrowser(this);
  browser_->setObjectName("browser");
  connect(browser_, &FrameSetBrowser::currentFrameSetChanged, this, &MainWindow::setCurrentFrameSet);
  addDock("browser", tr("Frame-sets"), browser_, Qt::LeftDockWidgetArea);

  scene_ = new SceneView(this);
  scene_->setObjectName("scene");
  connect(scene_, &SceneView::cameraClicked, this, &MainWindow::setCurrentCamera);
  addDock("scene", tr("3D scene"), scene_, Qt::RightDockWidgetArea);

  annotationPanel_ = new AnnotationPanel(session_, this);
  annotationPanel_->setObjectName("annotation");
  connect(annotationPanel_, &AnnotationPanel::message, this, [this](const QString& m) { statusBar()->showMessage(m, 5000); });
  // Scrolled rather than squeezed when the dock is short.
  auto* annotationScroll = new QScrollArea(this);
  annotationScroll->setWidget(annotationPanel_);
  annotationScroll->setWidgetResizable(true);
  annotationScroll->setFrameShape(QFrame::NoFrame);
  addDock("annotation", tr("Annotation"), annotationScroll, Qt::LeftDockWidgetArea);

  fusion_ = new FusionPanel(this);
  fusion_->setObjectName("fusion");
  fusion_->setSelectionProvider([this] { return browser_->selectedFrameSets(); });
  connect(fusion_, &FusionPanel::frameSetActivated, this, &MainWindow::setCurrentFrameSet);
  fusion_->setRuns(runs_);
  connect(fusion_, &FusionPanel::finished, this, [this] {
    const auto& out = fusion_->output();
    if (out && out->error.isEmpty() && !out->cancelled) statusBar()->showMessage(tr("Saved the run in %1").arg(out->path), 8000);
  });
  addDock("fusion", tr("Fusion"), fusion_, Qt::RightDockWidgetArea);

  runsPanel_ = new RunsPanel(runs_, this);
  runsPanel_->setObjectName("runs");
  addDock("runs", tr("Runs"), runsPanel_, Qt::RightDockWidgetArea);
  comparison_ = new RunComparisonPanel(runs_, this);
  comparison_->setObjectName("compare");
  connect(comparison_, &RunComparisonPanel::frameSetActivated, this, &MainWindow::setCurrentFrameSet);
  addDock("compare", tr("Compare runs"), comparison_, Qt::RightDockWidgetArea);
  connect(runsPanel_, &RunsPanel::compareRequested, this, [this](int a, int b) {
    comparison_->compare(a, b);
    showPanel("compare");
  });

  matching_ = new MatchingPanel(this);
  matching_->setObjectName("matching");
  connect(matching_, &MatchingPanel::frameSetActivated, this, &MainWindow::setCurrentFrameSet);
  matching_->setRuns(runs_);
  addDock("matching", tr("Matching"), matching_, Qt::RightDockWidgetArea);

  historyView_ = new AnnotationHistoryView(session_, this);
  historyView_->setObjectName("history");
  addDock("history", tr("History"), historyView_, Qt::RightDockWidgetArea);
  arrangeDocks();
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

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  undoAction_ = edit->addAction(tr("&Undo"));
  undoAction_->setShortcut(QKeySequence::Undo);
  undoAction_->setToolTip(tr("Undo the last edit and go to where it was made"));
  connect(undoAction_, &QAction::triggered, this, [this] {
    flushClicks();
    if (const AnnotationEdit* e = session_->undo()) statusBar()->showMessage(tr("Undone: %1").arg(session_->describe(*e)), 5000);
  });
  redoAction_ = edit->addAction(tr("&Redo"));
  redoAction_->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Y), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)});
  connect(redoAction_, &QAction::triggered, this, [this] {
    flushClicks();
    if (const AnnotationEdit* e = session_->redo()) statusBar()->showMessage(tr("Redone: %1").arg(session_->describe(*e)), 5000);
  });
  undoAction_->setEnabled(false);
  redoAction_->setEnabled(false);
  edit->addSeparator();
  auto addEdit = [this, edit](const QString& text, const QKeySequence& key, const std::function<void()>& f) {
    QAction* a = edit->addAction(text);
    a->setShortcut(key);
    a->setShortcutContext(Qt::WindowShortcut);
    connect(a, &QAction::triggered, this, [this, f] {
      flushClicks();
      f();
    });
    addAction(a);
    return a;
  };
  addEdit(tr("&Delete joint"), QKeySequence(Qt::Key_Delete), [this] { editCurrentJoint(ClearJoint); });
  addEdit(tr("Toggle &visible/occluded"), QKeySequence(Qt::Key_V), [this] { editCurrentJoint(ToggleVisibility); });
  addEdit(tr("Swap &left and right"), QKeySequence(Qt::Key_M), [this] { editCurrentJoint(SwapLeftRight); });
  addEdit(tr("&Accept proposed joint"), QKeySequence(Qt::Key_A), [this] { editCurrentJoint(AcceptProposal); });
  addEdit(tr("Accept proposals in this &view"), QKeySequence(Qt::CTRL | Qt::Key_A), [this] { editCurrentJoint(AcceptViewProposals); });
  addEdit(tr("Accept proposals in &every view"), QKeySequence(Qt::SHIFT | Qt::Key_A), [this] {
    const ToolResult r = session_->run([](AnnotationTool& t) { return t.acceptAllProposals(); });
    showResult(r, tr("Accepted %n proposed joint(s) in every view", nullptr, r.count));
  });
  edit->addSeparator();
  addEdit(tr("Add &person"), QKeySequence(Qt::Key_P), [this] { annotationPanel_->addPerson(); });
  addEdit(tr("Assign &identity"), QKeySequence(Qt::Key_I), [this] { annotationPanel_->assignChosenIdentity(); });
  addEdit(tr("&Copy from previous frame-set"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C), [this] {
    const ToolResult r = session_->run([](AnnotationTool& t) { return t.copyPrevious(); });
    showResult(r, tr("Copied %n joint(s) from the previous frame-set", nullptr, r.count));
  });

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  for (const auto& [key, dock] : docks_) {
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

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* keys = help->addAction(tr("&Keyboard shortcuts"));
  keys->setShortcut(QKeySequence::HelpContents);
  connect(keys, &QAction::triggered, this, &MainWindow::showShortcuts);
  QAction* about = help->addAction(tr("&About mvreid studio"));
  connect(about, &QAction::triggered, this, &MainWindow::showAbout);
}

void MainWindow::showAbout() {
  QMessageBox::about(this, tr("About mvreid studio"),
                     tr("<b>mvreid studio %1</b><br>People re-identification in calibrated multi-camera networks."
                        "<br><br>Qt %2<br>VTK %3<br>PCL %4<br>OpenCV %5")
                         .arg(QStringLiteral(MVREID_VERSION), QString::fromLatin1(qVersion()),
                              QString::fromLatin1(vtkVersion::GetVTKVersion()), QStringLiteral(PCL_VERSION_PRETTY),
                              QStringLiteral(CV_VERSION)));
}

void MainWindow::showShortcuts() {
  const QString text = tr("<table>"
                          "<tr><td><b>Page Down, Right</b></td><td>next frame-set</td></tr>"
                          "<tr><td><b>Page Up, Left</b></td><td>previous frame-set</td></tr>"
                          "<tr><td><b>N</b></td><td>next incomplete frame-set</td></tr>"
                          "<tr><td><b>P</b></td><td>add a person (from the picked detection, if any)</td></tr>"
                          "<tr><td><b>Click</b></td><td>place the armed joint (on the image only)</td></tr>"
                          "<tr><td><b>Drag</b></td><td>move a joint (kept on the image)</td></tr>"
                          "<tr><td colspan=2>Keys act on the view under the mouse and on the joint under it, else the armed one:</td></tr>"
                          "<tr><td><b>Delete</b></td><td>clear the joint</td></tr>"
                          "<tr><td><b>V</b></td><td>toggle visible/occluded</td></tr>"
                          "<tr><td><b>M</b></td><td>swap left and right</td></tr>"
                          "<tr><td><b>A</b></td><td>accept the proposal (under the mouse, else the armed joint's)</td></tr>"
                          "<tr><td><b>Ctrl+A</b></td><td>accept the person's proposals in this view</td></tr>"
                          "<tr><td><b>Shift+A</b></td><td>accept the person's proposals in every view</td></tr>"
                          "<tr><td><b>Ctrl+Shift+C</b></td><td>copy the previous frame-set's joints where they are missing</td></tr>"
                          "<tr><td><b>I</b></td><td>assign the chosen identity to the current annotation</td></tr>"
                          "<tr><td><b>Shift+click</b></td><td>pick a detection (then I makes it an annotation)</td></tr>"
                          "<tr><td><b>Ctrl+Z; Ctrl+Y, Ctrl+Shift+Z</b></td><td>undo; redo (both go to where the edit was made)</td></tr>"
                          "<tr><td><b>J</b></td><td>joint initials always shown</td></tr>"
                          "<tr><td><b>Wheel, right drag</b></td><td>zoom, pan a view</td></tr>"
                          "<tr><td><b>F</b></td><td>fit the views</td></tr>"
                          "<tr><td><b>Double click</b></td><td>enlarge a view / back to the grid (places nothing)</td></tr>"
                          "<tr><td><b>Home</b></td><td>reset the 3D view</td></tr>"
                          "</table>")
                           .replace(QStringLiteral("</table>"),
                                    tr("<tr><td><b>Z</b></td><td>maximise the current view / back to the grid</td></tr>"
                                       "<tr><td><b>F11</b></td><td>the views only / back to the panels</td></tr>"
                                       "<tr><td><b>Space</b></td><td>play / pause the frame-sets</td></tr>"
                                       "<tr><td><b>Ctrl+Shift+O</b></td><td>open fusion results</td></tr>") +
                                        QStringLiteral("</table>"));
  QMessageBox box(this);
  box.setWindowTitle(tr("Keyboard shortcuts"));
  box.setText(text);
  box.exec();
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
    imageProblems_.clear();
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
    images_->clear();
    runs_->setDataset(nullptr);  // the old runs go before the old dataset
    dataset_ = std::move(ds);
    truth_ = std::move(truth);
    imageProblems_.clear();
    candidates_->clear();
    session_->open(dataset_.get(), std::move(annotations), dir / kAnnotationsFileName);
    markMissingImages();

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
    if (!imageProblems_.empty())
      problems << tr("%n image(s) missing, first: %1", nullptr, static_cast<int>(imageProblems_.size())).arg(imageProblems_.begin()->first);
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
    v->setArmedJoint(dataset_ ? session_->tool().armedJoint() : -1);
    v->setShowInitials(initialsAction_->isChecked());
    connect(v, &CameraView::jointPlaced, this, &MainWindow::onJointPlaced);
    connect(v, &CameraView::jointMoved, this, &MainWindow::onJointMoved);
    connect(v, &CameraView::detectionPicked, this, &MainWindow::onDetectionPicked);
    connect(v, &CameraView::activated, this, &MainWindow::setCurrentCamera);
    connect(v, &CameraView::enlargeRequested, viewsPanel_, &ViewGrid::toggleMaximised);
    // Keys act on the view under the mouse.
    connect(v, &CameraView::hovered, this, &MainWindow::setCurrentCamera);
    views_.push_back(v);
  }
  viewsPanel_->setViews(views_);
  const int camera = std::min(session_->tool().camera(), std::max(0, n - 1));
  session_->update([camera](AnnotationTool& t) { t.setCamera(camera); });
  for (auto* v : views_) v->setSelected(v->cameraIndex() == camera);
}

const FrameSetFusionRecord* MainWindow::fusedRecord() const {
  const FusionRunEntry* run = runs_ ? runs_->currentRun() : nullptr;
  return run ? run->results.find(frameset_) : nullptr;
}

QString MainWindow::imagePathOf(int frameset, std::size_t camera) const {
  if (!dataset_) return {};
  const FrameSet* fs = dataset_->findFrameSet(frameset);
  if (!fs || camera >= rig_.cameras.size()) return {};
  return QString::fromStdString(dataset_->imagePath(*fs, rig_.cameras[camera].id).string());
}

void MainWindow::setCurrentFrameSet(int index) {
  if (!dataset_ || index == frameset_ || !dataset_->findFrameSet(index)) return;
  flushClicks();
  frameset_ = index;
  session_->update([index](AnnotationTool& t) { t.setFrameSet(index); });
  for (auto* v : views_) v->clearPickedOverlay();
  browser_->setCurrentFrameSet(index);
  refreshFrameSet();
}

void MainWindow::refreshFrameSet() {
  for (std::size_t c = 0; c < views_.size(); ++c) {
    const QString path = imagePathOf(frameset_, c);
    const auto problem = imageProblems_.find(path);
    views_[c]->setImageProblem(problem == imageProblems_.end() ? QString() : problem->second);
    views_[c]->setImage(problem == imageProblems_.end() ? images_->request(path) : QImage());
  }
  // Look ahead one frame-set each way.
  if (const auto pos = dataset_->frameSetPosition(frameset_)) {
    for (int d : {1, -1}) {
      const long p = static_cast<long>(*pos) + d;
      if (p >= 0 && p < static_cast<long>(dataset_->framesets.size())) {
        for (std::size_t c = 0; c < views_.size(); ++c) {
          images_->prefetch(imagePathOf(dataset_->framesets[static_cast<std::size_t>(p)].index, c));
        }
      }
    }
  }
  std::vector<scene::SceneSkeleton> skeletons;
  for (const PersonPose3D* pose : truth_.inFrameSet(frameset_)) {
    const auto pi = std::find_if(dataset_->persons.begin(), dataset_->persons.end(),
                                 [&](const DatasetPerson& p) { return p.id == pose->person; });
    skeletons.push_back({pose->skeleton, static_cast<int>(pi - dataset_->persons.begin()), true});
  }
  if (const FrameSetFusionRecord* record = fusedRecord()) {
    for (const auto& person : record->people) {
      int identity = static_cast<int>(dataset_->persons.size()) + person.person;
      for (const auto& src : person.sourcePerson) {
        if (src.empty()) continue;
        for (std::size_t i = 0; i < dataset_->persons.size(); ++i) {
          if (dataset_->persons[i].id == src) identity = static_cast<int>(i);
        }
        break;
      }
      skeletons.push_back({person.pose.skeleton, identity, false});
    }
  }
  scene_->setSkeletons(skeletons);
  refreshOverlays();
  refreshStatus();
}

void MainWindow::markMissingImages() {
  // A quick look at every image at open: the views of a missing one are marked at once.
  std::vector<std::pair<int, std::size_t>> missing;
  for (const FrameSet& f : dataset_->framesets) {
    for (std::size_t c = 0; c < dataset_->rig.cameras.size(); ++c) {
      const std::filesystem::path file = dataset_->imagePath(f, dataset_->rig.cameras[c].id);
      std::error_code ec;
      if (std::filesystem::is_regular_file(file, ec)) continue;
      imageProblems_[QString::fromStdString(file.string())] = tr("image missing: %1").arg(QString::fromStdString(file.string()));
      missing.emplace_back(f.index, c);
    }
  }
  session_->update([&](AnnotationTool& t) {
    for (const auto& [frameset, camera] : missing) t.setImageUnavailable(frameset, camera, true);
  });
}

void MainWindow::onImageReady(const QString& path, const QImage& image, const QString& error) {
  if (!dataset_) return;
  if (image.isNull() && !imageProblems_.count(path)) {
    imageProblems_[path] = error.isEmpty() ? tr("cannot read %1").arg(path) : error;
    // The tool refuses to place anything on an image nobody can see.
    for (const FrameSet& f : dataset_->framesets)
      for (std::size_t c = 0; c < rig_.cameras.size(); ++c)
        if (imagePathOf(f.index, c) == path) session_->update([&](AnnotationTool& t) { t.setImageUnavailable(f.index, c, true); });
    statusBar()->showMessage(tr("Cannot show an image: %1").arg(imageProblems_[path]));
  }
  for (std::size_t c = 0; c < views_.size(); ++c) {
    if (imagePathOf(frameset_, c) != path) continue;
    const auto problem = imageProblems_.find(path);
    views_[c]->setImageProblem(problem == imageProblems_.end() ? QString() : problem->second);
    views_[c]->setImage(image);
  }
}

void MainWindow::waitForImages() {
  images_->waitForIdle();
  QCoreApplication::processEvents();
}

void MainWindow::refreshOverlays() {
  if (!dataset_ || frameset_ < 0 || opening_) return;
  const Annotations& ann = session_->annotations();
  auto personIndex = [this](const std::string& id) {
    for (std::size_t i = 0; i < dataset_->persons.size(); ++i) {
      if (dataset_->persons[i].id == id) return static_cast<int>(i);
    }
    return 0;
  };
  std::optional<std::vector<ViewCandidateSet>> candidateSets;
  if (overlayActions_[static_cast<std::size_t>(OverlayKind::Candidates)]->isChecked()) {
    candidateSets = candidates_->candidates(*dataset_, ann, frameset_, fusion_->runOptions().detectorSpec());
  }
  for (std::size_t c = 0; c < views_.size(); ++c) {
    const std::string& cam = rig_.cameras[c].id;
    std::vector<OverlaySkeleton> overlays;
    const std::string& person = session_->tool().person();
    for (const PersonAnnotation* a : annotationsInView(ann, frameset_, cam)) {
      if (a->person == person) continue;
      overlays.push_back({OverlayKind::GroundTruth, a->skeleton(), toQColor(scene::identityColor(personIndex(a->person))), false, std::nullopt, std::nullopt, -1, {}});
    }
    bool marked = false;
    if (const FrameSetFusionRecord* record = fusedRecord()) {
      for (const auto& person : record->people) {
        if (c >= person.pose.reprojected.size()) continue;
        const std::string& src = c < person.sourcePerson.size() ? person.sourcePerson[c] : std::string();
        // Unmarked people keep one colour along their track, past the recording's persons.
        const int unmarked = static_cast<int>(dataset_->persons.size()) + (person.track ? *person.track : person.person);
        const QColor color = toQColor(scene::identityColor(src.empty() ? unmarked : personIndex(src)));
        // Per joint: a disc within the detection radius of the annotation, a cross beyond.
        std::optional<PerJoint<bool>> far;
        if (const PersonAnnotation* truth = src.empty() ? nullptr : findAnnotation(ann, frameset_, cam, src)) {
          PerJoint<bool> f{};
          const Skeleton2D& rp = person.pose.reprojected[c];
          for (int j = 0; j < kJointCount; ++j) {
            const auto& t = truth->joints[static_cast<std::size_t>(j)];
            const auto& q = rp.joints[static_cast<std::size_t>(j)];
            f[static_cast<std::size_t>(j)] = t.labelled() && std::hypot(q.x() - t.x, q.y() - t.y) > kDetectionRadiusPx;
          }
          far = f;
          marked = true;
        }
        overlays.push_back({OverlayKind::Fused, person.pose.reprojected[c], color, false, std::nullopt, far, person.person,
                            !person.track ? QString()
                            : person.filled ? tr("T%1 (filled)").arg(*person.track)
                                            : tr("T%1").arg(*person.track)});
        if (c < person.bestDetection.size() && person.bestDetection[c]) {
          overlays.push_back({OverlayKind::Detection, *person.bestDetection[c], color.lighter(140), true, std::nullopt, std::nullopt, -1, {}});
        }
      }
    }
    if (candidateSets && c < candidateSets->size()) {
      const ViewCandidateSet& set = (*candidateSets)[c];
      for (std::size_t i = 0; i < set.candidates.size(); ++i) {
        // Faint: every candidate of the detector, under the other overlays.
        QColor color = i < set.owner.size() ? toQColor(scene::identityColor(personIndex(set.owner[i]))) : QColor(210, 230, 255);
        color.setAlpha(110);
        overlays.insert(overlays.begin(), {OverlayKind::Candidates, set.candidates[i].skeleton, color, false, std::nullopt, std::nullopt, -1, {}});
      }
    }
    views_[c]->setOverlays(std::move(overlays));
    views_[c]->setLegend(marked && views_[c]->overlayVisible(OverlayKind::Fused)
                             ? tr("fused joint: \u25cf within %1 px of the annotation, \u2715 beyond").arg(kDetectionRadiusPx)
                             : QString());
    std::optional<PersonAnnotation> mine;
    if (const PersonAnnotation* a = findAnnotation(ann, frameset_, cam, person)) mine = *a;
    views_[c]->setAnnotation(mine, toQColor(scene::identityColor(personIndex(person))));
  }
  // Every proposal of the current person, in every view at once.
  std::vector<std::vector<JointProposal>> proposals(views_.size());
  for (const JointProposal& p : session_->tool().proposals())
    if (p.camera < proposals.size()) proposals[p.camera].push_back(p);
  for (std::size_t c = 0; c < views_.size(); ++c) views_[c]->setProposals(std::move(proposals[c]));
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

void MainWindow::flushClicks() {
  for (auto* v : views_) v->flushPendingClick();
}

void MainWindow::showResult(const ToolResult& r, const QString& done) {
  if (!r) {
    statusBar()->showMessage(session_->explain(r), 5000);
  } else if (!done.isEmpty()) {
    statusBar()->showMessage(r.skipped > 0 ? tr("%1; %n left out for their warning", nullptr, r.skipped).arg(done) : done, 5000);
  }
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
  flushClicks();
  const ToolResult r = session_->run([&](AnnotationTool& t) { return t.assignIdentity(person, everyView); });
  if (!r) {
    if (error) *error = session_->explain(r);
    return false;
  }
  statusBar()->showMessage(tr("Assigned identity %1 in %n view(s)", nullptr, std::max(1, r.count)).arg(QString::fromStdString(person)), 3000);
  return true;
}

void MainWindow::onDetectionPicked(int camera, const Skeleton2D& skeleton) {
  if (!dataset_ || frameset_ < 0) return;
  for (auto* v : views_)
    if (v->cameraIndex() != camera) v->clearPickedOverlay();
  PickedSkeleton picked;
  picked.frameset = frameset_;
  picked.camera = static_cast<std::size_t>(camera);
  picked.skeleton = skeleton;
  // A fused skeleton brings its reprojection in every view.
  const CameraView* view = views_[static_cast<std::size_t>(camera)];
  const int overlay = view->pickedOverlay();
  const FrameSetFusionRecord* record = fusedRecord();
  if (overlay >= 0 && record && view->overlays()[static_cast<std::size_t>(overlay)].kind == OverlayKind::Fused) {
    const int source = view->overlays()[static_cast<std::size_t>(overlay)].source;
    for (const auto& person : record->people) {
      if (person.person != source) continue;
      picked.everyView.resize(rig_.cameras.size());
      for (std::size_t c = 0; c < rig_.cameras.size() && c < person.pose.reprojected.size(); ++c)
        picked.everyView[c] = person.pose.reprojected[c];
    }
  }
  session_->update([&](AnnotationTool& t) {
    t.setCamera(camera);
    t.pick(std::move(picked));
  });
  statusBar()->showMessage(tr("Detection picked: choose its identity and press I, or add a person from it (P)"), 5000);
}

void MainWindow::onJointPlaced(int camera, int joint, QPointF pixel) {
  if (!dataset_ || frameset_ < 0) return;
  const ToolResult r = session_->run([&](AnnotationTool& t) {
    t.armJoint(joint);
    return t.place(static_cast<std::size_t>(camera), {pixel.x(), pixel.y()});
  });
  showResult(r, {});
}

void MainWindow::onJointMoved(int camera, int joint, QPointF, QPointF to) {
  if (!dataset_ || frameset_ < 0) return;
  const ToolResult r = session_->run([&](AnnotationTool& t) { return t.move(static_cast<std::size_t>(camera), joint, {to.x(), to.y()}); });
  showResult(r, {});
  if (!r) refreshOverlays();  // the view shows the annotation as it is
}

void MainWindow::editCurrentJoint(int action) {
  if (!dataset_ || frameset_ < 0) return;
  const int camera = session_->tool().camera();
  if (camera < 0 || camera >= static_cast<int>(views_.size())) return;
  const std::size_t c = static_cast<std::size_t>(camera);
  // The joint under the mouse, if any, else the armed one.
  std::optional<int> hovered;
  if (views_[c]->hoveredJoint() >= 0) hovered = views_[c]->hoveredJoint();
  std::optional<int> proposal;
  if (views_[c]->hoveredProposal() >= 0) proposal = views_[c]->hoveredProposal();
  ToolResult r;
  switch (action) {
    case ClearJoint: r = session_->run([&](AnnotationTool& t) { return t.clear(c, hovered); }); break;
    case ToggleVisibility: r = session_->run([&](AnnotationTool& t) { return t.toggleVisibility(c, hovered); }); break;
    case SwapLeftRight: r = session_->run([&](AnnotationTool& t) { return t.swapLeftRight(c); }); break;
    case AcceptProposal:
      r = session_->run([&](AnnotationTool& t) { return t.acceptProposal(c, proposal); });
      showResult(r, tr("Accepted the proposal"));
      return;
    case AcceptViewProposals:
      r = session_->run([&](AnnotationTool& t) { return t.acceptViewProposals(c); });
      showResult(r, tr("Accepted %n proposed joint(s)", nullptr, r.count));
      return;
  }
  showResult(r, {});
}

QStringList MainWindow::panelNames() {
  return {QStringLiteral("views"),  QStringLiteral("scene"),   QStringLiteral("browser"), QStringLiteral("annotation"),
          QStringLiteral("fusion"), QStringLiteral("runs"),    QStringLiteral("compare"), QStringLiteral("matching")};
}

void MainWindow::showPanel(const QString& panel, bool enlarge) {
  if (auto it = docks_.find(panel); it != docks_.end()) {
    it->second->show();
    it->second->raise();
    // Screenshots of a result panel: give its column most of the window's width.
    if (enlarge && !layoutRestored_) applyDefaultProportions();  // not later, over this
    if (enlarge && dockWidgetArea(it->second) == Qt::RightDockWidgetArea) resizeDocks({it->second}, {width() * 3 / 5}, Qt::Horizontal);
  }
}

QImage MainWindow::screenshot(const QString& panel) {
  if (panel.isEmpty()) return grab().toImage();
  if (panel == QLatin1String("scene")) return scene_->grabFramebuffer();
  if (panel == QLatin1String("views")) return viewsPanel_->grab().toImage();
  if (auto it = docks_.find(panel); it != docks_.end()) return it->second->widget()->grab().toImage();
  return {};
}

}  // namespace mvreid
