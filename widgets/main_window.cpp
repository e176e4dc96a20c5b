#include "main_window.hpp"

#include <filesystem>

#include <QApplication>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <vtkVersion.h>
#include <opencv2/core/version.hpp>
#include <pcl/pcl_config.h>

#include "calibration/calibration_io.hpp"
#include "scene_view.hpp"
#include "studio_paths.hpp"

namespace mvreid {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("MainWindow");
  setWindowTitle(tr("mvreid studio"));
  scene_ = new SceneView(this);
  scene_->setObjectName("scene");
  setCentralWidget(scene_);
  statusCameras_ = new QLabel(this);
  statusBar()->addPermanentWidget(statusCameras_);
  createActions();
  resize(1280, 800);
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* openCal = file->addAction(tr("Open &calibration..."));
  connect(openCal, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open calibration"), QString(),
                                                      tr("Calibrations (*.json *.yaml *.yml *.txt);;All files (*)"));
    if (!path.isEmpty()) {
      QString error;
      if (!openCalibration(path, {}, &error)) {
        QMessageBox::warning(this, tr("Cannot open calibration"), error);
      }
    }
  });
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* reset = view->addAction(tr("&Reset 3D view"));
  reset->setShortcut(QKeySequence(Qt::Key_Home));
  connect(reset, &QAction::triggered, scene_, &SceneView::resetView);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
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

void MainWindow::showRig(const Rig& rig, const QString& title) {
  rig_ = rig;
  scene_->setRig(rig_);
  statusCameras_->setText(tr("%n camera(s)", nullptr, static_cast<int>(rig_.cameras.size())));
  setWindowTitle(tr("%1 - mvreid studio").arg(title));
}

bool MainWindow::openCalibration(const QString& path, const std::vector<std::string>& cameras, QString* error) {
  try {
    CalibrationReadOptions options;
    options.cameras = cameras;
    const Rig rig = readRig(std::filesystem::path(path.toStdString()), options);
    showRig(rig, QFileInfo(path).fileName());
    statusBar()->showMessage(tr("Opened calibration %1").arg(path), 5000);
    return true;
  } catch (const std::exception& e) {
    const QString message = QString::fromStdString(e.what());
    statusBar()->showMessage(message);
    if (error) *error = message;
    return false;
  }
}

bool MainWindow::openDemo(const QString& folder, QString* error) {
  const std::filesystem::path dir(folder.toStdString());
  if (!folder.isEmpty() && std::filesystem::exists(dir / "dataset.json")) {
    const auto cal = dir / "calibration.json";
    return openCalibration(QString::fromStdString(cal.string()), {}, error);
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

QStringList MainWindow::panelNames() { return {QStringLiteral("scene")}; }

QImage MainWindow::screenshot(const QString& panel) {
  if (panel == QLatin1String("scene")) {
    return scene_->grabFramebuffer();
  }
  return grab().toImage();
}

}  // namespace mvreid
