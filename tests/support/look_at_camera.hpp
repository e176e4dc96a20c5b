#pragma once
// A synthetic camera at `centre` looking at `target`, world z up, image y down (OpenCV frame).

#include <string>

#include <Eigen/Geometry>

#include "geometry/camera.hpp"

namespace mvreid::test {

inline Camera lookAtCamera(const std::string& id, const Eigen::Vector3d& centre, const Eigen::Vector3d& target,
                           const Eigen::Matrix3d& K, int width, int height) {
  Camera c;
  c.id = id;
  c.width = width;
  c.height = height;
  c.K = K;
  const Eigen::Vector3d z = (target - centre).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);  // points down in the world: image y down
  c.R.row(0) = x.transpose();
  c.R.row(1) = y.transpose();
  c.R.row(2) = z.transpose();
  c.t = -c.R * centre;
  return c;
}

}  // namespace mvreid::test
