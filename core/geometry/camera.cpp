#include "geometry/camera.hpp"

#include "util/error.hpp"

namespace mvreid {

Matrix34d Camera::extrinsics() const {
  Matrix34d E;
  E.leftCols<3>() = R;
  E.col(3) = t;
  return E;
}

Matrix34d Camera::projectionMatrix() const { return K * extrinsics(); }

bool Camera::hasDistortion() const {
  for (double d : distortion)
    if (d != 0.0) return true;
  return false;
}

std::optional<std::size_t> Rig::indexOf(const std::string& id) const {
  for (std::size_t i = 0; i < cameras.size(); ++i)
    if (cameras[i].id == id) return i;
  return std::nullopt;
}

const Camera& Rig::camera(const std::string& id) const {
  auto i = indexOf(id);
  if (!i) throw Error(source.file, "camera \"" + id + "\"", "", "not in the calibration");
  return cameras[*i];
}

std::vector<std::string> Rig::ids() const {
  std::vector<std::string> out;
  for (const auto& c : cameras) out.push_back(c.id);
  return out;
}

Rig toCameraWorld(const Rig& rig, std::size_t reference) {
  if (reference >= rig.cameras.size()) throw Error("no camera to take as the world frame");
  Rig out = rig;
  // New world = reference camera frame: X_old = R0^T (X_new - t0), so x_i = R_i R0^T X_new + (t_i - R_i R0^T t0).
  const Eigen::Matrix3d R0 = rig.cameras[reference].R;
  const Eigen::Vector3d t0 = rig.cameras[reference].t;
  for (auto& c : out.cameras) {
    const Eigen::Matrix3d R = c.R * R0.transpose();
    c.t = c.t - R * t0;
    c.R = R;
  }
  out.cameras[reference].R = Eigen::Matrix3d::Identity();
  out.cameras[reference].t = Eigen::Vector3d::Zero();
  out.world = WorldFrame::FirstCamera;
  return out;
}

Rig selectCameras(const Rig& rig, const std::vector<std::string>& ids) {
  Rig out = rig;
  out.cameras.clear();
  for (const auto& id : ids) out.cameras.push_back(rig.camera(id));
  return out;
}

}  // namespace mvreid
