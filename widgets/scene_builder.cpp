#include "scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

namespace mvreid::scene {

namespace {

constexpr std::array<Rgb, 10> kCameraPalette{{
    {255, 127, 14},   // orange
    {23, 190, 207},   // cyan
    {227, 119, 194},  // pink
    {188, 189, 34},   // olive
    {148, 103, 189},  // purple
    {255, 215, 0},    // gold
    {140, 86, 75},    // brown
    {127, 127, 255},  // periwinkle
    {255, 160, 160},  // salmon
    {120, 220, 140},  // mint
}};

constexpr std::array<Rgb, 8> kIdentityPalette{{
    {230, 25, 75},
    {60, 180, 75},
    {0, 130, 200},
    {245, 130, 48},
    {145, 30, 180},
    {70, 240, 240},
    {240, 50, 230},
    {210, 245, 60},
}};

vtkSmartPointer<vtkActor> lineActor(vtkPoints* points, vtkCellArray* lines, Rgb color, double width,
                                    double opacity = 1.0) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  const auto c = color.unit();
  actor->GetProperty()->SetColor(c[0], c[1], c[2]);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->SetOpacity(opacity);
  // Unlit so each element keeps its exact colour (the legend and the screenshot tests rely on it).
  actor->GetProperty()->LightingOff();
  return actor;
}

void insertPoint(vtkPoints* points, const Eigen::Vector3d& p) { points->InsertNextPoint(p.x(), p.y(), p.z()); }

void insertLine(vtkCellArray* lines, vtkIdType a, vtkIdType b) {
  const vtkIdType ids[2] = {a, b};
  lines->InsertNextCell(2, ids);
}

Eigen::Vector3d anyPerpendicular(const Eigen::Vector3d& v) {
  const Eigen::Vector3d probe = std::abs(v.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return (probe - probe.dot(v) * v).normalized();
}

}  // namespace

Rgb cameraColor(std::size_t index) { return kCameraPalette[index % kCameraPalette.size()]; }

Rgb identityColor(int identity) {
  const auto n = static_cast<int>(kIdentityPalette.size());
  return kIdentityPalette[static_cast<std::size_t>(((identity % n) + n) % n)];
}

Frustum cameraFrustum(const Camera& camera, double depth) {
  Frustum f;
  f.apex = camera.centre();
  const Eigen::Matrix3d Kinv = camera.K.inverse();
  const double w = camera.width > 0 ? camera.width : 2.0 * camera.K(0, 2) + 1.0;
  const double h = camera.height > 0 ? camera.height : 2.0 * camera.K(1, 2) + 1.0;
  // Outer edges of the image (pixel centres are integers, so the border is at -0.5).
  const std::array<Eigen::Vector2d, 4> pixels{{{-0.5, -0.5}, {w - 0.5, -0.5}, {w - 0.5, h - 0.5}, {-0.5, h - 0.5}}};
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector3d ray = Kinv * Eigen::Vector3d(pixels[i].x(), pixels[i].y(), 1.0);
    const Eigen::Vector3d inCamera = ray / ray.z() * depth;
    f.corners[i] = camera.R.transpose() * (inCamera - camera.t);
  }
  return f;
}

Eigen::Vector3d rigFocus(const Rig& rig) {
  if (rig.cameras.empty()) {
    return Eigen::Vector3d::Zero();
  }
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& cam : rig.cameras) {
    const Eigen::Vector3d d = cam.opticalAxis().normalized();
    const Eigen::Matrix3d M = Eigen::Matrix3d::Identity() - d * d.transpose();
    A += M;
    b += M * cam.centre();
    centroid += cam.centre();
  }
  centroid /= static_cast<double>(rig.cameras.size());
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  if (rig.cameras.size() < 2 || s(2) < 1e-3 * s(0)) {
    // Parallel axes (or one camera): a point some way in front of the cameras.
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    for (const auto& cam : rig.cameras) {
      axis += cam.opticalAxis().normalized();
    }
    return centroid + axis.normalized() * 2.0;
  }
  return svd.solve(b);
}

double rigScale(const Rig& rig) {
  if (rig.cameras.empty()) {
    return 1.0;
  }
  const Eigen::Vector3d focus = rigFocus(rig);
  std::vector<double> d;
  for (const auto& cam : rig.cameras) {
    d.push_back((cam.centre() - focus).norm());
  }
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  const double m = d[d.size() / 2];
  return std::isfinite(m) && m > 1e-6 ? m : 1.0;
}

double defaultFrustumDepth(const Rig& rig) { return 0.22 * rigScale(rig); }

Floor estimateFloor(const Rig& rig) {
  Floor floor;
  if (rig.cameras.empty()) {
    return floor;
  }
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  for (const auto& cam : rig.cameras) {
    up -= cam.R.row(1).transpose();  // image y points down
  }
  up.normalize();
  // Snap to a world axis within 20 degrees.
  Eigen::Index axis = 0;
  up.cwiseAbs().maxCoeff(&axis);
  if (std::abs(up(axis)) > std::cos(20.0 * M_PI / 180.0)) {
    const double sign = up(axis) > 0 ? 1.0 : -1.0;
    up = Eigen::Vector3d::Zero();
    up(axis) = sign;
  }
  floor.up = up;
  const Eigen::Vector3d focus = rigFocus(rig);
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& cam : rig.cameras) {
    lowest = std::min(lowest, cam.centre().dot(up));
  }
  if (rig.world == WorldFrame::Source && lowest > -0.5) {
    floor.origin = focus - focus.dot(up) * up;  // the plane through the world origin
  } else {
    const double height = std::min(focus.dot(up) - 1.0, lowest - 0.5);
    floor.origin = focus + (height - focus.dot(up)) * up;
  }
  double reach = 0.0;
  for (const auto& cam : rig.cameras) {
    Eigen::Vector3d d = cam.centre() - floor.origin;
    d -= d.dot(up) * up;
    reach = std::max(reach, d.norm());
  }
  const double scale = rigScale(rig);
  floor.spacing = scale > 4.0 ? 1.0 : 0.5;
  floor.halfSize = std::max(1.0, std::ceil(1.05 * reach / floor.spacing) * floor.spacing);
  return floor;
}

Floor floorOnPlane(const Floor& rigFloor, const FloorPlane& plane) {
  Floor floor = rigFloor;
  floor.up = plane.normal;
  floor.origin = rigFloor.origin - plane.height(rigFloor.origin) * plane.normal;
  return floor;
}

std::optional<Eigen::Vector2d> worldToDisplay(vtkCamera* camera, int width, int height, const Eigen::Vector3d& point) {
  if (width <= 0 || height <= 0) {
    return std::nullopt;
  }
  vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(static_cast<double>(width) / height, -1.0, 1.0);
  const double in[4] = {point.x(), point.y(), point.z(), 1.0};
  double out[4];
  m->MultiplyPoint(in, out);
  if (out[3] <= 1e-12) {
    return std::nullopt;
  }
  const double nx = out[0] / out[3];
  const double ny = out[1] / out[3];
  return Eigen::Vector2d((nx + 1.0) * 0.5 * width, (ny + 1.0) * 0.5 * height);
}

struct SceneBuilder::CameraActors {
  vtkSmartPointer<vtkActor> frustum;
  vtkSmartPointer<vtkActor> plane;
  vtkSmartPointer<vtkBillboardTextActor3D> name;
  Frustum geometry;
};

SceneBuilder::SceneBuilder(vtkRenderer* renderer, SceneOptions options) : renderer_(renderer), options_(options) {
  rebuildStatic();
}

SceneBuilder::~SceneBuilder() {
  clearCameras();
  clearSkeletons();
  for (auto& p : staticProps_) {
    renderer_->RemoveViewProp(p);
  }
}

void SceneBuilder::setOptions(const SceneOptions& options) {
  options_ = options;
  setRig(rig_);
}

void SceneBuilder::clearCameras() {
  for (auto& c : cameras_) {
    renderer_->RemoveViewProp(c.frustum);
    if (c.plane) renderer_->RemoveViewProp(c.plane);
    if (c.name) renderer_->RemoveViewProp(c.name);
  }
  cameras_.clear();
}

void SceneBuilder::clearSkeletons() {
  for (auto& p : skeletons_) {
    renderer_->RemoveViewProp(p);
  }
  skeletons_.clear();
}

void SceneBuilder::rebuildStatic() {
  for (auto& p : staticProps_) {
    renderer_->RemoveViewProp(p);
  }
  staticProps_.clear();
  const double scale = rig_.cameras.empty() ? 1.0 : rigScale(rig_);

  if (options_.showFloor) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    const Eigen::Vector3d u = anyPerpendicular(floor_.up);
    const Eigen::Vector3d v = floor_.up.cross(u);
    const int n = static_cast<int>(std::round(floor_.halfSize / floor_.spacing));
    for (int i = -n; i <= n; ++i) {
      const double s = i * floor_.spacing;
      insertPoint(points, floor_.origin + s * u - floor_.halfSize * v);
      insertPoint(points, floor_.origin + s * u + floor_.halfSize * v);
      insertLine(lines, points->GetNumberOfPoints() - 2, points->GetNumberOfPoints() - 1);
      insertPoint(points, floor_.origin + s * v - floor_.halfSize * u);
      insertPoint(points, floor_.origin + s * v + floor_.halfSize * u);
      insertLine(lines, points->GetNumberOfPoints() - 2, points->GetNumberOfPoints() - 1);
    }
    auto grid = lineActor(points, lines, Rgb{90, 90, 96}, 1.0);
    grid->PickableOff();
    renderer_->AddActor(grid);
    staticProps_.push_back(grid);
  }

  if (options_.showAxes) {
    const double length = 0.25 * scale;
    const std::array<Rgb, 3> colors{{{255, 0, 0}, {0, 255, 0}, {0, 0, 255}}};
    for (int a = 0; a < 3; ++a) {
      auto points = vtkSmartPointer<vtkPoints>::New();
      auto lines = vtkSmartPointer<vtkCellArray>::New();
      insertPoint(points, Eigen::Vector3d::Zero());
      insertPoint(points, Eigen::Vector3d::Unit(a) * length);
      insertLine(lines, 0, 1);
      auto axis = lineActor(points, lines, colors[static_cast<std::size_t>(a)], 3.0);
      axis->PickableOff();
      renderer_->AddActor(axis);
      staticProps_.push_back(axis);
    }
  }
}

void SceneBuilder::setPeopleFloor(const std::optional<FloorPlane>& plane) {
  const bool same = plane.has_value() == peopleFloor_.has_value() &&
                    (!plane || (plane->normal == peopleFloor_->normal && plane->offset == peopleFloor_->offset));
  if (same) return;
  peopleFloor_ = plane;
  floor_ = estimateFloor(rig_);
  if (peopleFloor_) floor_ = floorOnPlane(floor_, *peopleFloor_);
  rebuildStatic();
}

void SceneBuilder::setRig(const Rig& rig) {
  rig_ = rig;
  clearCameras();
  peopleFloor_.reset();  // belongs to the people of the previous rig
  floor_ = estimateFloor(rig_);
  depth_ = rig_.cameras.empty() ? 0.3 : defaultFrustumDepth(rig_);
  rebuildStatic();

  for (std::size_t i = 0; i < rig_.cameras.size(); ++i) {
    const Camera& cam = rig_.cameras[i];
    CameraActors actors;
    actors.geometry = cameraFrustum(cam, depth_);
    const Rgb color = cameraColor(i);

    auto points = vtkSmartPointer<vtkPoints>::New();
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    insertPoint(points, actors.geometry.apex);
    for (const auto& c : actors.geometry.corners) {
      insertPoint(points, c);
    }
    for (vtkIdType k = 1; k <= 4; ++k) {
      insertLine(lines, 0, k);
      insertLine(lines, k, k % 4 + 1);
    }
    actors.frustum = lineActor(points, lines, color, options_.frustumLineWidth);
    renderer_->AddActor(actors.frustum);

    if (options_.showImagePlanes) {
      auto quadPoints = vtkSmartPointer<vtkPoints>::New();
      for (const auto& c : actors.geometry.corners) {
        insertPoint(quadPoints, c);
      }
      auto quads = vtkSmartPointer<vtkCellArray>::New();
      const vtkIdType ids[4] = {0, 1, 2, 3};
      quads->InsertNextCell(4, ids);
      auto tcoords = vtkSmartPointer<vtkFloatArray>::New();
      tcoords->SetNumberOfComponents(2);
      // Texture rows go bottom-up, image rows top-down.
      const float tc[4][2] = {{0.f, 1.f}, {1.f, 1.f}, {1.f, 0.f}, {0.f, 0.f}};
      for (const auto& t : tc) {
        tcoords->InsertNextTuple(t);
      }
      auto poly = vtkSmartPointer<vtkPolyData>::New();
      poly->SetPoints(quadPoints);
      poly->SetPolys(quads);
      poly->GetPointData()->SetTCoords(tcoords);
      auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
      mapper->SetInputData(poly);
      actors.plane = vtkSmartPointer<vtkActor>::New();
      actors.plane->SetMapper(mapper);
      const auto c = color.unit();
      actors.plane->GetProperty()->SetColor(c[0], c[1], c[2]);
      actors.plane->GetProperty()->SetOpacity(0.18);
      actors.plane->GetProperty()->LightingOff();
      renderer_->AddActor(actors.plane);
    }

    if (options_.showNames) {
      actors.name = vtkSmartPointer<vtkBillboardTextActor3D>::New();
      actors.name->SetInput(cam.id.c_str());
      const Eigen::Vector3d top = 0.5 * (actors.geometry.corners[0] + actors.geometry.corners[1]);
      actors.name->SetPosition(top.x(), top.y(), top.z());
      actors.name->GetTextProperty()->SetFontSize(14);
      actors.name->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
      actors.name->GetTextProperty()->SetJustificationToCentered();
      actors.name->GetTextProperty()->SetVerticalJustificationToBottom();
      actors.name->PickableOff();
      renderer_->AddActor(actors.name);
    }
    cameras_.push_back(std::move(actors));
  }
  if (selected_ >= static_cast<int>(cameras_.size())) {
    selected_ = -1;
  }
  applySelection();
}

void SceneBuilder::setSkeletons(const std::vector<SceneSkeleton>& skeletons) {
  clearSkeletons();
  const double jointSize = 8.0;
  for (const auto& s : skeletons) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    auto verts = vtkSmartPointer<vtkCellArray>::New();
    std::array<vtkIdType, kJointCount> id{};
    for (int j = 0; j < kJointCount; ++j) {
      id[static_cast<std::size_t>(j)] = -1;
      if (s.skeleton.valid[static_cast<std::size_t>(j)]) {
        id[static_cast<std::size_t>(j)] = points->InsertNextPoint(s.skeleton.joints[static_cast<std::size_t>(j)].data());
        const vtkIdType v = id[static_cast<std::size_t>(j)];
        verts->InsertNextCell(1, &v);
      }
    }
    for (const auto& [a, b] : skeletonBones()) {
      const vtkIdType ia = id[static_cast<std::size_t>(a)];
      const vtkIdType ib = id[static_cast<std::size_t>(b)];
      if (ia >= 0 && ib >= 0) {
        insertLine(lines, ia, ib);
      }
    }
    const Rgb color = identityColor(s.identity);
    auto bones = lineActor(points, lines, color, s.groundTruth ? 2.0 : 4.0, s.groundTruth ? 0.7 : 1.0);
    if (s.groundTruth) {
      bones->GetProperty()->SetLineStipplePattern(0xF0F0);
    }
    bones->PickableOff();
    renderer_->AddActor(bones);
    skeletons_.push_back(bones);

    auto jointPoly = vtkSmartPointer<vtkPolyData>::New();
    jointPoly->SetPoints(points);
    jointPoly->SetVerts(verts);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(jointPoly);
    auto joints = vtkSmartPointer<vtkActor>::New();
    joints->SetMapper(mapper);
    const auto c = color.unit();
    if (s.groundTruth) {
      joints->GetProperty()->SetColor(1.0, 1.0, 1.0);
    } else {
      joints->GetProperty()->SetColor(c[0], c[1], c[2]);
    }
    joints->GetProperty()->SetPointSize(static_cast<float>(s.groundTruth ? jointSize * 0.6 : jointSize));
    joints->GetProperty()->RenderPointsAsSpheresOn();
    joints->PickableOff();
    renderer_->AddActor(joints);
    skeletons_.push_back(joints);
  }
}

void SceneBuilder::setSelectedCamera(int index) {
  selected_ = index >= 0 && index < static_cast<int>(cameras_.size()) ? index : -1;
  applySelection();
}

void SceneBuilder::applySelection() {
  for (std::size_t i = 0; i < cameras_.size(); ++i) {
    const bool on = static_cast<int>(i) == selected_;
    cameras_[i].frustum->GetProperty()->SetLineWidth(
        static_cast<float>(on ? 2.0 * options_.frustumLineWidth : options_.frustumLineWidth));
    if (cameras_[i].plane && !cameras_[i].plane->GetTexture()) {
      cameras_[i].plane->GetProperty()->SetOpacity(on ? 0.35 : 0.18);
    }
  }
}

void SceneBuilder::setCameraImage(std::size_t index, int width, int height, const unsigned char* rgb) {
  if (index >= cameras_.size() || !cameras_[index].plane || width <= 0 || height <= 0 || !rgb) {
    return;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(image->GetScalarPointer());
  // VTK images start at the bottom row; the texture coordinates flip it back.
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    std::copy_n(rgb + static_cast<std::size_t>(height - 1 - y) * row, row, dst + static_cast<std::size_t>(y) * row);
  }
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
  texture->InterpolateOn();
  cameras_[index].plane->SetTexture(texture);
  cameras_[index].plane->GetProperty()->SetColor(1.0, 1.0, 1.0);
  cameras_[index].plane->GetProperty()->SetOpacity(0.85);
}

void SceneBuilder::resetView() {
  vtkCamera* cam = renderer_->GetActiveCamera();
  const Eigen::Vector3d focus = rig_.cameras.empty() ? Eigen::Vector3d::Zero() : rigFocus(rig_);
  const Eigen::Vector3d up = floor_.up;
  // Look down at about 40 degrees from a side: every frustum and the floor stay visible.
  Eigen::Vector3d side = anyPerpendicular(up);
  if (!rig_.cameras.empty()) {
    Eigen::Vector3d first = rig_.cameras.front().centre() - focus;
    first -= first.dot(up) * up;
    if (first.norm() > 1e-6) {
      // Between the first two cameras, so the nearest frustums do not cover the others.
      side = first.normalized();
      if (rig_.cameras.size() > 1) {
        Eigen::Vector3d second = rig_.cameras[1].centre() - focus;
        second -= second.dot(up) * up;
        if (second.norm() > 1e-6 && (side + second.normalized()).norm() > 1e-3) {
          side = (side + second.normalized()).normalized();
        }
      }
    }
  }
  const Eigen::Vector3d dir = (std::cos(0.7) * side + std::sin(0.7) * up).normalized();
  const double distance = 2.5 * (rig_.cameras.empty() ? 3.0 : rigScale(rig_));
  const Eigen::Vector3d eye = focus + distance * dir;
  cam->SetFocalPoint(focus.x(), focus.y(), focus.z());
  cam->SetPosition(eye.x(), eye.y(), eye.z());
  cam->SetViewUp(up.x(), up.y(), up.z());
  cam->OrthogonalizeViewUp();
  renderer_->ResetCamera();
  renderer_->ResetCameraClippingRange();
}

std::optional<std::size_t> SceneBuilder::cameraAtDisplay(double x, double y, int width, int height) const {
  vtkCamera* cam = renderer_->GetActiveCamera();
  std::optional<std::size_t> best;
  double bestDepth = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d eye(cam->GetPosition());
  for (std::size_t i = 0; i < cameras_.size(); ++i) {
    const Frustum& f = cameras_[i].geometry;
    std::array<Eigen::Vector2d, 5> p;
    bool ok = true;
    const auto apex = worldToDisplay(cam, width, height, f.apex);
    if (!apex) continue;
    p[0] = *apex;
    for (std::size_t k = 0; k < 4; ++k) {
      const auto q = worldToDisplay(cam, width, height, f.corners[k]);
      if (!q) {
        ok = false;
        break;
      }
      p[k + 1] = *q;
    }
    if (!ok) continue;
    // Inside the union of the five triangles/quad that make up the projected pyramid.
    auto inTriangle = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
      auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
      const Eigen::Vector2d q(x, y);
      const double d1 = cross(b - a, q - a), d2 = cross(c - b, q - b), d3 = cross(a - c, q - c);
      const bool neg = d1 < 0 || d2 < 0 || d3 < 0, pos = d1 > 0 || d2 > 0 || d3 > 0;
      return !(neg && pos);
    };
    bool inside = inTriangle(p[1], p[2], p[3]) || inTriangle(p[1], p[3], p[4]);
    for (std::size_t k = 1; k <= 4 && !inside; ++k) {
      inside = inTriangle(p[0], p[k], p[k % 4 + 1]);
    }
    // A few pixels of slack around the apex, where the pyramid is thinnest.
    inside = inside || (p[0] - Eigen::Vector2d(x, y)).norm() < 6.0;
    if (!inside) continue;
    const double depth = (f.apex - eye).norm();
    if (depth < bestDepth) {
      bestDepth = depth;
      best = i;
    }
  }
  return best;
}

}  // namespace mvreid::scene
