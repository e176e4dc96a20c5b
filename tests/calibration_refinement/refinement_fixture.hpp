#pragma once
// Shared by the calibration refinement tests: the synthetic demo they refine (6 frame-sets,
// generated once per binary) and the distance of a rig from the truth after the gauge, which
// reprojection cannot fix, measured with Eigen's own Umeyama fit of the camera centres (not the
// module's alignRigs).

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "geometry/camera.hpp"
#include "synthetic/synthetic_demo.hpp"

namespace mvreid::test {

inline const DemoScene& refinementDemo() {
  static const DemoScene s = [] {
    DemoOptions o;
    o.framesets = 6;
    return generateDemoScene(o);
  }();
  return s;
}

struct RigDistance {
  double centre = 0, rotation = 0, focal = 0;  // largest over the cameras: metres, radians, relative
};

// `rig`'s cameras against `truth`'s (same order) after the similarity that lays rig's centres onto
// truth's, or as they are.
inline RigDistance rigDistance(const Rig& rig, const Rig& truth, bool gauge = true) {
  Eigen::Matrix3Xd a(3, rig.cameras.size()), b(3, rig.cameras.size());
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    a.col(static_cast<Eigen::Index>(i)) = rig.cameras[i].centre();
    b.col(static_cast<Eigen::Index>(i)) = truth.cameras[i].centre();
  }
  const Eigen::Matrix4d T = gauge ? Eigen::Matrix4d(Eigen::umeyama(a, b, true)) : Eigen::Matrix4d::Identity();
  const double s = std::cbrt(T.topLeftCorner<3, 3>().determinant());
  const Eigen::Matrix3d Q = T.topLeftCorner<3, 3>() / s;
  RigDistance d;
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const Eigen::Vector3d C = s * Q * rig.cameras[i].centre() + T.topRightCorner<3, 1>();
    d.centre = std::max(d.centre, (C - truth.cameras[i].centre()).norm());
    // The camera's rotation in truth's world against truth's.
    d.rotation = std::max(d.rotation, Eigen::AngleAxisd(rig.cameras[i].R * Q.transpose() * truth.cameras[i].R.transpose()).angle());
    d.focal = std::max(d.focal, std::abs(rig.cameras[i].K(0, 0) / truth.cameras[i].K(0, 0) - 1));
  }
  return d;
}

}  // namespace mvreid::test
