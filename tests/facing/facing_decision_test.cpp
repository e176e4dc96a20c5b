// Which way a skeleton faces and what evidence decides, against closed-form cases: a standing
// person turned to known headings, evidence at known angles to it.

#include "facing/facing_decision.hpp"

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

FacingEvidence towards(double a, double weight, FacingCue cue = FacingCue::Face) {
  FacingEvidence e;
  e.cue = cue;
  e.direction = heading(a);
  e.weight = weight;
  return e;
}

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

TEST(FacingSupport, CountsCosinesBeyondTheAmbiguousBandBySign) {
  const Eigen::Vector3d f = heading(0);
  // Straight ahead counts in full, straight behind in full against.
  EXPECT_DOUBLE_EQ(facingSupport(f, {towards(0, 2.0)}), 2.0);
  EXPECT_DOUBLE_EQ(facingSupport(f, {towards(M_PI, 2.0)}), -2.0);
  // 60 degrees off: cos 0.5, counted from the band's edge (0.3) over what is left of it.
  EXPECT_NEAR(facingSupport(f, {towards(M_PI / 3, 1.0)}), (0.5 - kFacingAmbiguity) / (1 - kFacingAmbiguity), 1e-12);
  EXPECT_NEAR(facingSupport(f, {towards(2 * M_PI / 3, 1.0)}), -(0.5 - kFacingAmbiguity) / (1 - kFacingAmbiguity), 1e-12);
  // Near the side (cos below 0.3): nothing.
  EXPECT_DOUBLE_EQ(facingSupport(f, {towards(M_PI / 2 - 0.2, 5.0)}), 0.0);
  // Pieces add up.
  EXPECT_DOUBLE_EQ(facingSupport(f, {towards(0, 1.0), towards(M_PI, 3.0)}), -2.0);
}

TEST(DecideFacing, SwapsWhenTheEvidenceSaysMirroredAndGivesTheProbability) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  // The skeleton faces 0.4 rad; a face seen at 0.4 + pi: it is mirrored.
  const std::vector<FacingEvidence> behind = {towards(0.4 + M_PI, 1.5)};
  const auto d = decideFacing(turned(0.4), up, behind);
  ASSERT_TRUE(d);
  EXPECT_TRUE(d->swapped);
  EXPECT_LT((d->direction - heading(0.4 + M_PI)).norm(), 1e-9);
  EXPECT_NEAR(d->confidence, 1.0 / (1.0 + std::exp(-1.5)), 1e-12);
  ASSERT_EQ(d->evidence.size(), 1u);
  // Its mirror image facing the face is right as it is, with the same confidence.
  const auto m = decideFacing(mirroredSkeleton(turned(0.4)), up, behind);
  ASSERT_TRUE(m);
  EXPECT_FALSE(m->swapped);
  EXPECT_LT((m->direction - heading(0.4 + M_PI)).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(m->confidence, d->confidence);
  // No evidence: nothing decided, one half; no shoulders: no facing at all.
  const auto none = decideFacing(turned(0.4), up, {});
  ASSERT_TRUE(none);
  EXPECT_FALSE(none->swapped);
  EXPECT_DOUBLE_EQ(none->confidence, 0.5);
  Skeleton3D noShoulder = turned(0.4);
  noShoulder.valid[static_cast<int>(Joint::RightShoulder)] = false;
  EXPECT_FALSE(decideFacing(noShoulder, up, behind));
}

TEST(BodyUpDirection, IsTheNeckAboveTheHips) {
  const auto u = bodyUpDirection(turned(1.0));
  ASSERT_TRUE(u);
  // standingPerson: neck at (0, 0, 1.50), hips' centre at (0, 0, 0.95).
  EXPECT_LT((*u - Eigen::Vector3d::UnitZ()).norm(), 1e-9);
  EXPECT_FALSE(horizontalDirection(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d::UnitZ()));
  EXPECT_LT((*horizontalDirection(Eigen::Vector3d(3, 4, 7), Eigen::Vector3d::UnitZ()) - Eigen::Vector3d(0.6, 0.8, 0)).norm(), 1e-12);
}

}  // namespace
}  // namespace mvreid
