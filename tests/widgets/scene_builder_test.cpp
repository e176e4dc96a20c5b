// The Qt-free scene: frustum geometry against the core's projection, the rig's focus and floor
// against a closed-form rig, and an offscreen render whose frustum pixels must appear where
// VTK's own world->display transform puts the camera centres.

#include <cmath>

#include <QtTest>
#include <Eigen/Geometry>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "geometry/projection.hpp"
#include "widgets/scene_builder.hpp"
#include "widget_test_support.hpp"

using namespace mvreid;

namespace {

// A camera at `centre` looking at `target`, upright with respect to world +z.
Camera lookAt(const std::string& id, const Eigen::Vector3d& centre, const Eigen::Vector3d& target) {
  Camera cam;
  cam.id = id;
  cam.width = 640;
  cam.height = 480;
  cam.K << 500, 0, 319.5, 0, 520, 239.5, 0, 0, 1;
  const Eigen::Vector3d z = (target - centre).normalized();
  const Eigen::Vector3d down(0, 0, -1);
  const Eigen::Vector3d y = (down - down.dot(z) * z).normalized();
  const Eigen::Vector3d x = y.cross(z);
  cam.R.row(0) = x.transpose();
  cam.R.row(1) = y.transpose();
  cam.R.row(2) = z.transpose();
  cam.t = -cam.R * centre;
  return cam;
}

Rig ringRig(int n, const Eigen::Vector3d& target) {
  Rig rig;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    rig.cameras.push_back(lookAt("cam" + std::to_string(i), Eigen::Vector3d(4 * std::cos(a), 4 * std::sin(a), 2.5), target));
  }
  return rig;
}

// RGB pixels of an offscreen window, turned into a QImage with rows top-down.
QImage capture(vtkRenderWindow* window) {
  const int* size = window->GetSize();
  const int w = size[0], h = size[1];
  vtkNew<vtkUnsignedCharArray> data;
  window->GetPixelData(0, 0, w - 1, h - 1, 0, data);
  QImage image(w, h, QImage::Format_RGB32);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = data->GetPointer(3 * (static_cast<vtkIdType>(y) * w + x));
      image.setPixel(x, h - 1 - y, qRgb(p[0], p[1], p[2]));
    }
  }
  return image;
}

Eigen::Vector2d vtkDisplay(vtkRenderer* renderer, const Eigen::Vector3d& X) {
  vtkNew<vtkCoordinate> c;
  c->SetCoordinateSystemToWorld();
  c->SetValue(X.x(), X.y(), X.z());
  const double* d = c->GetComputedDoubleDisplayValue(renderer);
  return {d[0], d[1]};
}

}  // namespace

class SceneBuilderTest : public QObject {
  Q_OBJECT
private slots:
  void frustumCornersProjectToImageCorners() {
    const Camera cam = lookAt("c", Eigen::Vector3d(3, -2, 2.2), Eigen::Vector3d(0.2, 0.1, 1.0));
    const double depth = 0.7;
    const scene::Frustum f = scene::cameraFrustum(cam, depth);
    QVERIFY((f.apex - cam.centre()).norm() < 1e-12);
    const std::array<Eigen::Vector2d, 4> expected{{{-0.5, -0.5}, {639.5, -0.5}, {639.5, 479.5}, {-0.5, 479.5}}};
    for (std::size_t k = 0; k < 4; ++k) {
      const Eigen::Vector2d px = projectPointUnchecked(cam, f.corners[k]);
      QVERIFY2((px - expected[k]).norm() < 1e-9, qPrintable(QString("corner %1").arg(k)));
      QVERIFY(std::abs(depthInCamera(cam, f.corners[k]) - depth) < 1e-12);
    }
  }

  void focusAndFloorOfARing() {
    const Eigen::Vector3d target(0.3, -0.2, 1.0);
    const Rig rig = ringRig(5, target);
    QVERIFY((scene::rigFocus(rig) - target).norm() < 1e-9);
    std::vector<double> distances;
    for (const auto& cam : rig.cameras) distances.push_back((cam.centre() - target).norm());
    std::sort(distances.begin(), distances.end());
    QVERIFY(std::abs(scene::rigScale(rig) - distances[2]) < 1e-9);  // the median of five
    const scene::Floor floor = scene::estimateFloor(rig);
    QVERIFY((floor.up - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
    QVERIFY(std::abs(floor.origin.z()) < 1e-12);  // source world: the plane through the origin
    QVERIFY(floor.halfSize >= 4.0);
  }

  void worldToDisplayAgreesWithVtkCoordinate() {
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(640, 400);
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    scene::SceneBuilder builder(renderer);
    builder.setRig(ringRig(4, Eigen::Vector3d(0, 0, 1)));
    builder.resetView();
    for (const auto& cam : builder.rig().cameras) {
      const auto ours = scene::worldToDisplay(renderer->GetActiveCamera(), 640, 400, cam.centre());
      QVERIFY(ours.has_value());
      QVERIFY(((*ours) - vtkDisplay(renderer, cam.centre())).norm() < 0.5);
    }
  }

  void offscreenFrustumsAreDrawnAtTheirCentres() {
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(800, 600);
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.1, 0.1, 0.12);
    window->AddRenderer(renderer);
    scene::SceneBuilder builder(renderer);
    const Rig rig = ringRig(5, Eigen::Vector3d(0, 0, 1));
    builder.setRig(rig);
    builder.resetView();
    window->Render();
    const QImage image = capture(window);
    QCOMPARE(image.size(), QSize(800, 600));

    for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
      const scene::Rgb c = scene::cameraColor(i);
      auto isMine = [&](QRgb p) { return test::colorNear(p, c.r, c.g, c.b, 10); };
      const Eigen::Vector2d apex = vtkDisplay(renderer, rig.cameras[i].centre());
      const QPointF apexImage(apex.x(), 600 - apex.y());
      QVERIFY2(test::countNear(image, apexImage, 4, isMine) > 0,
               qPrintable(QString("camera %1: no frustum colour at its centre (%2, %3)").arg(i).arg(apexImage.x()).arg(apexImage.y())));

      // Every pixel of this camera's colour lies inside its projected frustum's bounding box.
      const scene::Frustum f = scene::cameraFrustum(rig.cameras[i], builder.frustumDepth());
      double x0 = apex.x(), x1 = apex.x(), y0 = apex.y(), y1 = apex.y();
      for (const auto& corner : f.corners) {
        const Eigen::Vector2d d = vtkDisplay(renderer, corner);
        x0 = std::min(x0, d.x()), x1 = std::max(x1, d.x()), y0 = std::min(y0, d.y()), y1 = std::max(y1, d.y());
      }
      int inside = 0, outside = 0;
      for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
          if (!isMine(image.pixel(x, y))) continue;
          const double dy = 600 - 1 - y + 0.5, dx = x + 0.5;
          (dx >= x0 - 4 && dx <= x1 + 4 && dy >= y0 - 4 && dy <= y1 + 4 ? inside : outside)++;
        }
      }
      QVERIFY2(inside > 30, qPrintable(QString("camera %1: only %2 frustum pixels").arg(i).arg(inside)));
      QVERIFY2(outside == 0, qPrintable(QString("camera %1: %2 pixels of its colour outside its frustum").arg(i).arg(outside)));
    }
  }

  void cameraAtDisplayHitsTheFrustum() {
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(640, 480);
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    scene::SceneBuilder builder(renderer);
    Rig rig;
    rig.cameras.push_back(lookAt("only", Eigen::Vector3d(4, 0, 2.5), Eigen::Vector3d(0, 0, 1)));
    builder.setRig(rig);
    builder.resetView();
    const scene::Frustum f = scene::cameraFrustum(rig.cameras[0], builder.frustumDepth());
    Eigen::Vector3d mid = Eigen::Vector3d::Zero();
    for (const auto& c : f.corners) mid += c / 4.0;
    const Eigen::Vector2d p = vtkDisplay(renderer, 0.5 * (mid + f.apex));
    QCOMPARE(builder.cameraAtDisplay(p.x(), p.y(), 640, 480), std::optional<std::size_t>(0));
    const Eigen::Vector2d floorPoint = vtkDisplay(renderer, Eigen::Vector3d(-3, 0, 0));
    QVERIFY(!builder.cameraAtDisplay(floorPoint.x(), floorPoint.y(), 640, 480).has_value());
  }

  void peopleFloorMovesTheGridOntoThePlane() {
    vtkNew<vtkRenderer> renderer;
    scene::SceneBuilder builder(renderer);
    const Rig rig = ringRig(5, Eigen::Vector3d(0.3, -0.2, 1.0));
    builder.setRig(rig);
    const scene::Floor rigFloor = builder.floor();
    const int props = renderer->GetViewProps()->GetNumberOfItems();
    // A plane 0.5 m up along a normal tilted from z: n . X = 0.5.
    const Eigen::Vector3d n = Eigen::Vector3d(0.1, 0.0, 1.0).normalized();
    builder.setPeopleFloor(FloorPlane{n, -0.5, 6});
    const scene::Floor& f = builder.floor();
    QVERIFY((f.up - n).norm() < 1e-15);
    QVERIFY(std::abs(n.dot(f.origin) - 0.5) < 1e-12);
    QVERIFY(((f.origin - rigFloor.origin).cross(n)).norm() < 1e-12);  // dropped along the normal
    QCOMPARE(f.halfSize, rigFloor.halfSize);
    QCOMPARE(renderer->GetViewProps()->GetNumberOfItems(), props);  // the grid replaced, not added
    builder.setPeopleFloor(std::nullopt);
    QVERIFY((builder.floor().origin - rigFloor.origin).norm() < 1e-15);
    builder.setPeopleFloor(FloorPlane{n, -0.5, 6});
    builder.setRig(rig);  // another dataset: its people are not known yet
    QVERIFY((builder.floor().up - rigFloor.up).norm() < 1e-15);
  }

  void skeletonsAreAddedAndReplaced() {
    vtkNew<vtkRenderer> renderer;
    scene::SceneBuilder builder(renderer);
    const int before = renderer->GetViewProps()->GetNumberOfItems();
    scene::SceneSkeleton s;
    for (int j = 0; j < kJointCount; ++j) {
      s.skeleton.joints[static_cast<std::size_t>(j)] = Eigen::Vector3d(0, 0, 1.7 - 0.1 * j);
      s.skeleton.valid[static_cast<std::size_t>(j)] = true;
    }
    builder.setSkeletons({s, s});
    QCOMPARE(renderer->GetViewProps()->GetNumberOfItems(), before + 4);  // bones + joints each
    builder.setSkeletons({s});
    QCOMPARE(renderer->GetViewProps()->GetNumberOfItems(), before + 2);
    QVERIFY(scene::identityColor(0).r != scene::identityColor(1).r || scene::identityColor(0).g != scene::identityColor(1).g);
  }
};

QTEST_MAIN(SceneBuilderTest)
#include "scene_builder_test.moc"
