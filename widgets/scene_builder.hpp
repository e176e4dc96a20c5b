#pragma once
// The 3D scene of a rig in plain VTK (no Qt), so it can be built and checked with an offscreen
// render window: camera frustums shaped by their intrinsics, with names and image planes,
// world axes, a floor grid, and 3D skeletons coloured by person identity.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <vtkSmartPointer.h>

#include "fusion/floor_plane.hpp"
#include "geometry/camera.hpp"
#include "overlay/view_overlays.hpp"
#include "skeleton/skeleton.hpp"

class vtkActor;
class vtkBillboardTextActor3D;
class vtkCamera;
class vtkProp;
class vtkRenderer;
class vtkTexture;

namespace mvreid::scene {

struct Rgb {
  unsigned char r = 0, g = 0, b = 0;
  std::array<double, 3> unit() const { return {r / 255.0, g / 255.0, b / 255.0}; }
};

// Distinct colours, none of them pure red, green or blue (those are the world axes).
Rgb cameraColor(std::size_t index);
Rgb identityColor(int identity);

// The apex (camera centre) and the four image corners pushed to `depth` metres along the
// optical axis, in world coordinates; corners in image order: top-left, top-right,
// bottom-right, bottom-left.
struct Frustum {
  Eigen::Vector3d apex;
  std::array<Eigen::Vector3d, 4> corners;
};
Frustum cameraFrustum(const Camera& camera, double depth);

// The point nearest to every optical axis in the least-squares sense: where the rig looks.
Eigen::Vector3d rigFocus(const Rig& rig);
// A length that represents the rig: the median camera distance from rigFocus (1 m if unknown).
double rigScale(const Rig& rig);
// Frustum depth used by the scene: a fraction of the rig scale.
double defaultFrustumDepth(const Rig& rig);

// Floor plane: cameras are mounted upright, so the average image-up direction is the world up.
// It snaps to a world axis when close to one; the floor goes through the world origin for a
// source world frame (capture systems put their origin on the floor) and about one metre
// below the rig focus otherwise.
struct Floor {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double halfSize = 3.0;
  double spacing = 0.5;
};
Floor estimateFloor(const Rig& rig);
// The rig's floor moved onto a plane found under fused people (core estimateFloorPlane): the
// plane's normal becomes up and the grid centre drops onto the plane.
Floor floorOnPlane(const Floor& rigFloor, const FloorPlane& plane);

// A true or fused 3D skeleton and the identity its colour stands for (overlay/view_overlays.hpp).
using SceneSkeleton = mvreid::SceneSkeleton;

struct SceneOptions {
  bool showImagePlanes = true;
  bool showNames = true;
  bool showAxes = true;
  bool showFloor = true;
  double frustumLineWidth = 2.0;
};

// World point -> display pixel of a renderer of the given size (origin bottom-left, as VTK),
// from the camera's composite projection matrix. nullopt for points behind the viewer.
std::optional<Eigen::Vector2d> worldToDisplay(vtkCamera* camera, int width, int height,
                                              const Eigen::Vector3d& point);

// Owns the actors it adds to a renderer and rebuilds them when the content changes.
class SceneBuilder {
public:
  explicit SceneBuilder(vtkRenderer* renderer, SceneOptions options = {});
  ~SceneBuilder();
  SceneBuilder(const SceneBuilder&) = delete;
  SceneBuilder& operator=(const SceneBuilder&) = delete;

  void setOptions(const SceneOptions& options);
  const SceneOptions& options() const { return options_; }

  void setRig(const Rig& rig);
  const Rig& rig() const { return rig_; }
  const Floor& floor() const { return floor_; }
  // The floor under fused people (nullopt: back to the rig's estimate); setRig clears it.
  void setPeopleFloor(const std::optional<FloorPlane>& plane);
  double frustumDepth() const { return depth_; }

  void setSkeletons(const std::vector<SceneSkeleton>& skeletons);
  std::size_t skeletonCount() const { return skeletons_.size(); }

  // Highlights one camera's frustum (thicker lines); -1 for none.
  void setSelectedCamera(int index);
  int selectedCamera() const { return selected_; }

  // Shows an RGB image (row-major, 8 bits per channel, top row first) on a camera's image plane.
  void setCameraImage(std::size_t index, int width, int height, const unsigned char* rgb);

  // Points the renderer's camera at the rig from above and outside and fits everything.
  void resetView();

  // The camera whose frustum covers a display pixel of a renderer of the given size
  // (origin bottom-left), nearest apex first; nullopt if none.
  std::optional<std::size_t> cameraAtDisplay(double x, double y, int width, int height) const;

  vtkRenderer* renderer() const { return renderer_; }

private:
  struct CameraActors;
  void clearCameras();
  void clearSkeletons();
  void rebuildStatic();
  void applySelection();

  vtkRenderer* renderer_;
  SceneOptions options_;
  Rig rig_;
  Floor floor_;
  std::optional<FloorPlane> peopleFloor_;
  double depth_ = 0.3;
  int selected_ = -1;
  std::vector<CameraActors> cameras_;
  std::vector<vtkSmartPointer<vtkProp>> staticProps_;
  std::vector<vtkSmartPointer<vtkProp>> skeletons_;
};

}  // namespace mvreid::scene
