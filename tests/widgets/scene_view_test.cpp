// The 3D view widget under a real (virtual) X display: the five Panoptic demo cameras are
// drawn as frustums where VTK's camera projects their centres, clicks select cameras, and the
// wheel zooms.

#include <QSignalSpy>
#include <QtTest>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include "calibration/calibration_io.hpp"
#include "widget_test_support.hpp"
#include "widgets/scene_view.hpp"
#include "widgets/studio_paths.hpp"

using namespace mvreid;

namespace {

// VTK display coordinates (origin bottom-left) of a world point, through vtkCoordinate.
Eigen::Vector2d vtkDisplay(vtkRenderer* renderer, const Eigen::Vector3d& X) {
  vtkNew<vtkCoordinate> c;
  c->SetCoordinateSystemToWorld();
  c->SetValue(X.x(), X.y(), X.z());
  const double* d = c->GetComputedDoubleDisplayValue(renderer);
  return {d[0], d[1]};
}

Rig panopticRig(const std::filesystem::path& file) {
  CalibrationReadOptions options;
  options.cameras = panopticDemoCameras();
  return readRig(file, options);
}

}  // namespace

class SceneViewTest : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() { QSurfaceFormat::setDefaultFormat(SceneView::defaultFormat()); }

  void panopticFrustumsAtProjectedCentres() {
    MVREID_QT_SHARED_FILE(file, "data/panoptic-demo/camera_parameters.json");
    const Rig rig = panopticRig(file);
    QCOMPARE(rig.cameras.size(), std::size_t(5));

    SceneView view;
    view.resize(900, 700);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setRig(rig);
    QTest::qWait(50);
    const QImage image = view.grabFramebuffer();
    const QSize device = image.size();
    QVERIFY(device.width() >= 900 && device.height() >= 700);
    image.save(QDir::temp().filePath("mvreid_scene_view_test.png"));
    QCOMPARE(view.renderWindow()->GetSize()[0], device.width());

    for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
      const scene::Rgb c = scene::cameraColor(i);
      const Eigen::Vector2d d = vtkDisplay(view.renderer(), rig.cameras[i].centre());
      QVERIFY2(d.x() > 0 && d.x() < device.width() && d.y() > 0 && d.y() < device.height(), "camera centre off screen");
      const QPointF p(d.x(), device.height() - d.y());
      const int hits = test::countNear(image, p, 4, [&](QRgb px) { return test::colorNear(px, c.r, c.g, c.b, 10); });
      QVERIFY2(hits > 0, qPrintable(QString("camera %1 (%2): no frustum pixel near its centre at (%3, %4)")
                                        .arg(i)
                                        .arg(QString::fromStdString(rig.cameras[i].id))
                                        .arg(p.x())
                                        .arg(p.y())));
    }
    // A point of the view far from every camera centre shows none of their colours.
    int strays = 0;
    const QPointF corner(5, 5);
    for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
      const scene::Rgb c = scene::cameraColor(i);
      strays += test::countNear(image, corner, 4, [&](QRgb px) { return test::colorNear(px, c.r, c.g, c.b, 10); });
    }
    QCOMPARE(strays, 0);
  }

  void clickSelectsTheCameraUnderTheCursor() {
    MVREID_QT_SHARED_FILE(file, "data/panoptic-demo/camera_parameters.json");
    const Rig rig = panopticRig(file);
    SceneView view;
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setRig(rig);
    QSignalSpy spy(&view, &SceneView::cameraClicked);
    const std::size_t target = 2;
    const scene::Frustum f = scene::cameraFrustum(rig.cameras[target], view.scene().frustumDepth());
    Eigen::Vector3d mid = Eigen::Vector3d::Zero();
    for (const auto& c : f.corners) mid += c / 4.0;
    // Inside the pyramid, close to the apex, where other frustums are unlikely to overlap.
    const Eigen::Vector2d d = vtkDisplay(view.renderer(), 0.8 * f.apex + 0.2 * mid);
    QTest::mouseClick(&view, Qt::LeftButton, {}, view.displayToWidget(d.x(), d.y()));
    QCOMPARE(spy.count(), 1);
    const int picked = spy.takeFirst().at(0).toInt();
    QCOMPARE(view.scene().selectedCamera(), picked);
    QCOMPARE(picked, static_cast<int>(target));
  }

  void wheelZoomsAndDragOrbits() {
    Rig rig;
    Camera cam;
    cam.id = "a";
    cam.width = 640;
    cam.height = 480;
    cam.K << 500, 0, 319.5, 0, 500, 239.5, 0, 0, 1;
    cam.t = Eigen::Vector3d(0, 0, 4);
    rig.cameras.push_back(cam);
    SceneView view;
    view.resize(400, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setRig(rig);
    vtkCamera* camera = view.renderer()->GetActiveCamera();
    const double before = camera->GetDistance();
    QWheelEvent wheel(QPointF(200, 150), view.mapToGlobal(QPointF(200, 150)), QPoint(), QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    QVERIFY(camera->GetDistance() < before * 0.9);

    double p0[3];
    camera->GetPosition(p0);
    QTest::mousePress(&view, Qt::LeftButton, {}, QPoint(100, 150));
    QMouseEvent move(QEvent::MouseMove, QPointF(180, 150), view.mapToGlobal(QPointF(180, 150)), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&view, &move);
    QTest::mouseRelease(&view, Qt::LeftButton, {}, QPoint(180, 150));
    double p1[3];
    camera->GetPosition(p1);
    QVERIFY(std::abs(p1[0] - p0[0]) + std::abs(p1[1] - p0[1]) + std::abs(p1[2] - p0[2]) > 1e-3);
  }
};

QTEST_MAIN(SceneViewTest)
#include "scene_view_test.moc"
