#pragma once
// The studio's main window. It owns the open dataset (or bare calibration) and its fusion runs,
// gives the camera views the middle of the window and tabs the panels in one dock area beside
// them (the user can rearrange them; the layout is kept in QSettings, View > Reset layout brings
// the default back, F11 shows the views alone); every computation is delegated to core.

#include <exception>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QMainWindow>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "dataset/ground_truth.hpp"
#include "geometry/camera.hpp"
#include "overlay/view_overlays.hpp"
#include "widgets/camera_view.hpp"

class QAction;
class QActionGroup;
class QDockWidget;
class QGridLayout;
class QLabel;
class QMenu;

namespace mvreid {

class AnnotationController;
class AnnotationHistoryView;
class AnnotationPanel;
class AnnotationSession;
class DockLayout;
class FrameSetBrowser;
class FusionPanel;
class FusionRuns;
class FrameSetImages;
class RunComparisonPanel;
class RunsPanel;
class ViewGrid;
class CandidateSource;
class MatchingPanel;
class SceneView;

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  // `restoreLayout` false ignores the saved dock layout (reproducible screenshots).
  explicit MainWindow(QWidget* parent = nullptr, bool restoreLayout = true);
  ~MainWindow() override;

  // Shows the cameras of a calibration file (optionally only `cameras`, in that order).
  // Returns false and reports the error in the status bar (and `error`) on failure.
  bool openCalibration(const QString& path, const std::vector<std::string>& cameras = {}, QString* error = nullptr);
  // Opens a dataset folder (dataset.json, annotations.json, ground_truth.json).
  bool openDataset(const QString& folder, QString* error = nullptr);
  // The built-in demo folder: its dataset if it holds one, else the Panoptic demo cameras.
  bool openDemo(const QString& folder, QString* error = nullptr);
  // Opens a fusion results file of the open dataset and shows it; refuses one of another
  // recording with core's message (checkFusionResultsMatchDataset).
  bool openResults(const QString& path, QString* error = nullptr);

  bool hasDataset() const { return dataset_ != nullptr; }
  const Dataset* dataset() const { return dataset_.get(); }
  const Rig& rig() const { return rig_; }
  const GroundTruth3D& groundTruth() const { return truth_; }
  AnnotationSession* session() const { return session_; }
  SceneView* sceneView() const { return scene_; }
  FrameSetBrowser* browser() const { return browser_; }
  FusionPanel* fusionPanel() const { return fusion_; }
  MatchingPanel* matchingPanel() const { return matching_; }
  FusionRuns* runs() const { return runs_; }
  RunsPanel* runsPanel() const { return runsPanel_; }
  RunComparisonPanel* comparisonPanel() const { return comparison_; }
  ViewGrid* viewGrid() const { return viewsPanel_; }
  QDockWidget* dock(const QString& panel) const;
  CameraView* cameraView(std::size_t camera) const;
  std::size_t cameraViewCount() const { return views_.size(); }

  void setCurrentFrameSet(int index);
  int currentFrameSet() const { return frameset_; }
  // The annotation tool's view, person and armed joint (AnnotationTool holds them).
  void setCurrentCamera(int camera);
  int currentCamera() const;
  void setCurrentPerson(const std::string& person);
  const std::string& currentPerson() const;
  void armJoint(int joint);
  int armedJoint() const;
  void setSequenceMode(bool on);
  // Gives the identity `person` to the detection picked (Shift+click) in the current view,
  // which becomes its annotation there, or else to the current person's annotation in the
  // current view (or in every view of the frame-set); one undo step, then continues with
  // that identity. Returns false with the reason in `error` (nothing to assign, identity taken).
  bool assignIdentity(const std::string& person, bool everyView, QString* error = nullptr);
  AnnotationPanel* annotationPanel() const { return annotationPanel_; }

  // Blocks until the current frame-set's images are decoded and shown (tests, screenshots).
  void waitForImages();

  // Renders the whole window, or one panel by name, into an image.
  QImage screenshot(const QString& panel = {});
  static QStringList panelNames();
  // Raises the dock of a panel so it is visible; `enlarge` (--panel) also gives a panel below
  // the views most of the window's height.
  void showPanel(const QString& panel, bool enlarge = false);

  static QStringList recentDatasets();

  // The default arrangement of the docks and their proportions (View > Reset layout).
  void resetLayout();
  // Only the camera views (F11), and back to the docks as they were.
  void setViewsOnly(bool on);
  bool viewsOnly() const;

protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;

private:
  bool openFailed(const std::exception& e, QString* error);
  void createDocks();
  void showCurrentRun();
  void createActions();
  void showRig(const Rig& rig, const QString& title);
  void rebuildViews();
  void refreshFrameSet();
  void refreshOverlays();
  void refreshStates();
  void refreshStatus();
  void rememberDataset(const QString& folder);
  void updateRecentMenu();
  // Follows the tool after an undo, a redo or a click: its frame-set and view become current.
  void followTool();
  // What the views and the 3D scene draw of the current frame-set, without the candidates.
  FrameSetOverlayInput overlayInput() const;

  std::unique_ptr<Dataset> dataset_;
  Rig rig_;
  GroundTruth3D truth_;
  int frameset_ = -1;
  bool opening_ = false;

  AnnotationSession* session_ = nullptr;
  AnnotationController* annotation_ = nullptr;  // the views' and Edit menu's annotation events
  FrameSetImages* images_ = nullptr;  // the shown frame-set's, and those that cannot be shown
  SceneView* scene_ = nullptr;
  FrameSetBrowser* browser_ = nullptr;
  FusionPanel* fusion_ = nullptr;
  MatchingPanel* matching_ = nullptr;
  FusionRuns* runs_ = nullptr;
  RunsPanel* runsPanel_ = nullptr;
  RunComparisonPanel* comparison_ = nullptr;
  ViewGrid* viewsPanel_ = nullptr;
  QAction* viewsOnlyAction_ = nullptr;
  std::vector<CameraView*> views_;
  AnnotationPanel* annotationPanel_ = nullptr;
  AnnotationHistoryView* historyView_ = nullptr;
  CandidateSource* candidates_ = nullptr;
  QAction* initialsAction_ = nullptr;
  DockLayout* docks_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  std::vector<QAction*> overlayActions_;
  QLabel* statusFrameSet_ = nullptr;
  QLabel* statusCamera_ = nullptr;
  QLabel* statusTool_ = nullptr;
};

}  // namespace mvreid
