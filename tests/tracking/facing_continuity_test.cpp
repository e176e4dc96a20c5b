// Facing over a track against closed-form cases: a standing person turned to known headings,
// and tracks whose labelling was flipped in known frame-sets.

#include "tracking/facing_continuity.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "../fusion/synthetic_rig.hpp"

namespace mvreid {
namespace {

Skeleton3D turned(double heading) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Skeleton3D s = test::standingPerson();
  for (auto& X : s.joints) X = R * X + Eigen::Vector3d(1, 2, 0);
  return s;
}

Skeleton3D mirroredSkeleton(const Skeleton3D& s) {
  Skeleton3D m = s;
  for (int j = 0; j < kJointCount; ++j) {
    m.joints[j] = s.joints[mirroredJoint(j)];
    m.valid[j] = s.valid[mirroredJoint(j)];
  }
  return m;
}

Eigen::Vector3d heading(double a) { return {std::cos(a), std::sin(a), 0.0}; }

TEST(FacingDirection, IsWhereTheChestPointsAndReversesWithTheSides) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  for (double a : {0.0, 0.7, 2.0, -2.5}) {
    const auto f = facingDirection(turned(a), up);
    ASSERT_TRUE(f);
    // standingPerson faces +x; its shoulders and hips are level, so the facing is exact.
    EXPECT_LT((*f - heading(a)).norm(), 1e-9) << a;
    const auto back = facingDirection(mirroredSkeleton(turned(a)), up);
    ASSERT_TRUE(back);
    EXPECT_LT((*back + heading(a)).norm(), 1e-9) << a;
  }
  // Up need not be a unit vector.
  EXPECT_LT((*facingDirection(turned(0.3), 3.0 * up) - heading(0.3)).norm(), 1e-9);
  Skeleton3D noHip = turned(0.0);
  noHip.valid[static_cast<int>(Joint::LeftHip)] = false;
  EXPECT_FALSE(facingDirection(noHip, up));
}

TEST(FacingFlips, FlippedFrameSetsOfASteadyTurnAreFoundAndATurnRoundIsKept) {
  // 10 frame-sets per second, the person turning at 45 degrees per second; frame-sets 3, 4
  // and 11 came out with the sides exchanged, 7 has no facing.
  std::vector<std::optional<Eigen::Vector3d>> facing;
  std::vector<double> times;
  for (int i = 0; i < 20; ++i) {
    times.push_back(i / 10.0);
    const double a = M_PI / 4 * times.back();
    facing.push_back((i == 3 || i == 4 || i == 11) ? -heading(a) : heading(a));
  }
  facing[7].reset();
  std::vector<bool> expected(20, false);
  expected[3] = expected[4] = expected[11] = true;
  EXPECT_EQ(facingFlips(facing, times, 1.0), expected);
  // A person turning round in 2 s, nothing flipped: frame-sets within the window face nearly
  // the same way, so none is flipped although the first and the last face opposite ways.
  facing.clear();
  for (int i = 0; i < 20; ++i) facing.push_back(heading(M_PI * i / 19.0));
  EXPECT_EQ(facingFlips(facing, times, 0.5), std::vector<bool>(20, false));
  // Sparse frame-sets of a fast turn, 100 degrees apart: neither agreement nor disagreement.
  facing.clear();
  times.clear();
  for (int i = 0; i < 6; ++i) {
    facing.push_back(heading(i * 100.0 * M_PI / 180.0));
    times.push_back(0.5 * i);
  }
  EXPECT_EQ(facingFlips(facing, times, 0.5), std::vector<bool>(6, false));
  // The labelling most frame-sets have stays: 3 of 5 face +x, the other 2 are flipped.
  facing = {heading(0), -heading(0), heading(0), -heading(0), heading(0)};
  EXPECT_EQ(facingFlips(facing, {0, 0.1, 0.2, 0.3, 0.4}, 1.0), std::vector<bool>({false, true, false, true, false}));
}

}  // namespace
}  // namespace mvreid
