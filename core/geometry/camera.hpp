#pragma once
// A calibrated camera and a rig of them, in the project's convention:
// world-to-camera extrinsics x_cam = R X + t in metres, pixels 0-based at pixel centres,
// OpenCV's distortion model (k1 k2 p1 p2 [k3 [k4 k5 k6 [s1 s2 s3 s4 [tau_x tau_y]]]]).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace mvreid {

using Matrix34d = Eigen::Matrix<double, 3, 4>;

struct Camera {
  std::string id;
  int width = 0;
  int height = 0;
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  std::vector<double> distortion;  // OpenCV order, 4, 5, 8, 12 or 14 values; empty means none
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();

  // Camera centre in the world: C = -R^T t.
  Eigen::Vector3d centre() const { return -R.transpose() * t; }
  // Optical axis (camera +z) in the world.
  Eigen::Vector3d opticalAxis() const { return R.row(2).transpose(); }
  // P = K [R | t].
  Matrix34d projectionMatrix() const;
  // [R | t], the calibrated projection used by triangulation.
  Matrix34d extrinsics() const;
  bool hasDistortion() const;
};

enum class WorldFrame { FirstCamera, Source };

// Where a calibration came from, as recorded by its reader.
struct CalibrationSource {
  std::string format;      // "panoptic", "campus", "qualisys", "opencv", "openptrack", "json"
  std::string convention;  // e.g. "world-to-camera R,t" or "camera pose in world (R, position)"
  std::string units;       // units of the source's translations, e.g. "centimetres"
  std::string file;
};

struct Rig {
  std::vector<Camera> cameras;
  WorldFrame world = WorldFrame::Source;
  CalibrationSource source;

  // Index of a camera by id, or nullopt.
  std::optional<std::size_t> indexOf(const std::string& id) const;
  const Camera& camera(const std::string& id) const;  // throws Error for an unknown id
  std::vector<std::string> ids() const;
};

// The rig re-expressed with camera `reference` (default the first) as the world frame (§2.1.1):
// that camera gets R = I, t = 0 and image projections are unchanged.
Rig toCameraWorld(const Rig& rig, std::size_t reference = 0);
// Selects and orders cameras by id; throws Error naming an unknown id.
Rig selectCameras(const Rig& rig, const std::vector<std::string>& ids);

}  // namespace mvreid
