#pragma once
// The studio's main window. It owns the open dataset (or bare calibration) and arranges the
// panels in dock widgets; every computation is delegated to core.

#include <optional>
#include <string>
#include <vector>

#include <QMainWindow>

#include "geometry/camera.hpp"

class QLabel;

namespace mvreid {

class SceneView;

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Shows the cameras of a calibration file (optionally only `cameras`, in that order).
  // Returns false and reports the error in the status bar (and `error`) on failure.
  bool openCalibration(const QString& path, const std::vector<std::string>& cameras = {}, QString* error = nullptr);
  // The built-in demo folder: its dataset if it holds one, else the Panoptic demo cameras.
  bool openDemo(const QString& folder, QString* error = nullptr);

  const Rig& rig() const { return rig_; }
  SceneView* sceneView() const { return scene_; }

  // Renders the whole window, or one panel by name ("scene"), into an image.
  QImage screenshot(const QString& panel = {});
  static QStringList panelNames();

private:
  void createActions();
  void showRig(const Rig& rig, const QString& title);
  void showAbout();

  SceneView* scene_ = nullptr;
  QLabel* statusCameras_ = nullptr;
  Rig rig_;
};

}  // namespace mvreid
