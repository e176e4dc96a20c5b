#pragma once
// Synthetic rigs for geometry tests: cameras on a circle looking at the origin.

#include <random>

#include <Eigen/Geometry>

#include "geometry/camera.hpp"
#include "geometry/rotation.hpp"
#include "support/look_at_camera.hpp"

namespace mvreid::test {

// The geometry tests' camera: non-square pixels and an off-centre principal point.
inline Camera lookAtCamera(const std::string& id, const Eigen::Vector3d& centre, const Eigen::Vector3d& target,
                           double f = 800, int w = 1280, int h = 720) {
  Eigen::Matrix3d K;
  K << f, 0, w / 2.0 - 0.5, 0, f * 1.01, h / 2.0 + 0.25, 0, 0, 1;
  return lookAtCamera(id, centre, target, K, w, h);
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
