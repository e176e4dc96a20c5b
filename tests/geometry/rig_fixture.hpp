#pragma once
// Synthetic rigs for geometry tests: cameras on a circle looking at the origin.

#include <random>

#include <Eigen/Geometry>

#include "geometry/camera.hpp"
#include "geometry/rotation.hpp"

namespace mvreid::test {

// A camera at `centre` looking at `target` with world z up (OpenCV frame: y down in the image).
inline Camera lookAtCamera(const std::string& id, const Eigen::Vector3d& centre, const Eigen::Vector3d& target,
                           double f = 800, int w = 1280, int h = 720) {
  Camera c;
  c.id = id;
  c.width = w;
  c.height = h;
  c.K << f, 0, w / 2.0 - 0.5, 0, f * 1.01, h / 2.0 + 0.25, 0, 0, 1;
  const Eigen::Vector3d z = (target - centre).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  c.R.row(0) = x.transpose();
  c.R.row(1) = y.transpose();
  c.R.row(2) = z.transpose();
  c.t = -c.R * centre;
  return c;
}

inline Rig circleRig(int n, double radius = 5.0, bool distorted = true) {
  Rig rig;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n + 0.3;
    Camera c = lookAtCamera("cam" + std::to_string(i), {radius * std::cos(a), radius * std::sin(a), 2.0 + 0.2 * i},
                            {0.1, -0.2, 1.0});
    if (distorted) c.distortion = {-0.2 + 0.02 * i, 0.05, 0.001, -0.0005, 0.01};
    rig.cameras.push_back(c);
  }
  return rig;
}

}  // namespace mvreid::test
