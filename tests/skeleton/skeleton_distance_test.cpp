#include "skeleton/skeleton_distance.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace mvreid {
namespace {

// A person seen from the front in an image: their right side on the image's left.
Skeleton2D frontal(double dx = 0.0) {
  Skeleton2D s;
  const double x[kJointCount] = {0, 0, -20, -25, -28, 20, 25, 28, -12, -13, -14, 12, 13, 14};
  const double y[kJointCount] = {0, 20, 25, 50, 75, 25, 50, 75, 80, 120, 160, 80, 120, 160};
  for (int j = 0; j < kJointCount; ++j) {
    s.joints[j] = Eigen::Vector2d(100 + x[j] + dx, 50 + y[j]);
    s.valid[j] = true;
  }
  return s;
}

TEST(SkeletonDistance, AMirroredSkeletonIsAtItsPersonSideFreeAndSaysItIsMirrored) {
  const Skeleton2D truth = frontal();
  const Skeleton2D mirrored = truth.mirrored();
  const SkeletonDistance d = compareSkeletons(mirrored, truth);
  // Joint for joint, every left/right joint is across the body: shoulders 40 px, elbows 50,
  // wrists 56, hips 24, knees 26, ankles 28 (twice each), head and neck 0.
  const double across = 2 * (40 + 50 + 56 + 24 + 26 + 28);
  EXPECT_EQ(d.asIsJoints, 14);
  EXPECT_NEAR(d.asIs(), across / 14, 1e-12);
  EXPECT_NEAR(d.mirrored(), 0.0, 1e-12);
  EXPECT_NEAR(d.sideFree(), 0.0, 1e-12);
  EXPECT_TRUE(d.mirroredIsCloser());
  // The right one: all three agree at 0 and it is not mirrored.
  const SkeletonDistance right = compareSkeletons(truth, truth);
  EXPECT_NEAR(right.asIs(), 0.0, 1e-12);
  EXPECT_NEAR(right.sideFree(), 0.0, 1e-12);
  EXPECT_NEAR(right.mirrored(), across / 14, 1e-12);
  EXPECT_FALSE(right.mirroredIsCloser());
}

TEST(SkeletonDistance, SideFreeTakesEachPairInItsNearerPairing) {
  const Skeleton2D truth = frontal();
  // Only the arms swapped, everything shifted 3 px: each pair's nearer pairing is 3 px off.
  Skeleton2D est = frontal(3.0);
  for (const auto& [a, b] : {std::pair{Joint::RightElbow, Joint::LeftElbow}, std::pair{Joint::RightWrist, Joint::LeftWrist}})
    std::swap(est.joints[static_cast<int>(a)], est.joints[static_cast<int>(b)]);
  const SkeletonDistance d = compareSkeletons(est, truth);
  EXPECT_EQ(d.sideFreeJoints, 14);
  EXPECT_NEAR(d.sideFree(), 3.0, 1e-12);
  // As a whole it is not mirrored: legs, hips and shoulders are on their sides.
  EXPECT_FALSE(d.mirroredIsCloser());
}

TEST(SkeletonDistance, JointsMissingOnEitherSideAreNotCompared) {
  Skeleton2D truth = frontal(), est = frontal(4.0);
  truth.valid[static_cast<int>(Joint::LeftAnkle)] = false;
  est.valid[static_cast<int>(Joint::Head)] = false;
  const SkeletonDistance d = compareSkeletons(est, truth);
  EXPECT_EQ(d.asIsJoints, 12);
  EXPECT_EQ(d.sideFreeJoints, 12);
  EXPECT_NEAR(d.asIs(), 4.0, 1e-12);
  EXPECT_NEAR(d.sideFree(), 4.0, 1e-12);
  // Nothing in common: no distance (infinite), and not mirrored.
  const SkeletonDistance none = compareSkeletons(Skeleton2D{}, truth);
  EXPECT_TRUE(std::isinf(none.sideFree()));
  EXPECT_FALSE(none.mirroredIsCloser());
}

TEST(SkeletonDistance, ViewsAddUpBeforeTheMean) {
  const Skeleton2D truth = frontal();
  SkeletonDistance sum = compareSkeletons(frontal(2.0), truth);  // 14 joints 2 px off
  Skeleton2D partial = frontal(8.0);
  for (int j = 2; j < kJointCount; ++j) partial.valid[j] = false;  // head and neck 8 px off
  sum.add(compareSkeletons(partial, truth));
  EXPECT_EQ(sum.sideFreeJoints, 16);
  EXPECT_NEAR(sum.sideFree(), (14 * 2.0 + 2 * 8.0) / 16, 1e-12);
}

TEST(SkeletonDistance, ThreeDimensionalAgainstLocatedJoints) {
  Skeleton3D fused;
  PerJoint<std::optional<Eigen::Vector3d>> located{};
  for (int j = 0; j < kJointCount; ++j) {
    // Right joints at x = -0.2, left at +0.2, head and neck at 0; heights by joint.
    const bool left = (j >= 5 && j <= 7) || j >= 11;
    const int side = mirroredJoint(j) == j ? 0 : (left ? 1 : -1);
    const Eigen::Vector3d p(0.2 * side, 0.0, 1.8 - 0.1 * j);
    located[j] = p;
    fused.joints[mirroredJoint(j)] = p + Eigen::Vector3d(0, 0.05, 0);  // mirrored, 5 cm off
    fused.valid[mirroredJoint(j)] = true;
  }
  located[static_cast<int>(Joint::RightKnee)].reset();
  const SkeletonDistance d = compareSkeletons(fused, located);
  EXPECT_TRUE(d.mirroredIsCloser());
  EXPECT_NEAR(d.mirrored(), 0.05, 1e-12);
  EXPECT_NEAR(d.sideFree(), 0.05, 1e-12);
  EXPECT_EQ(d.sideFreeJoints, 13);
  // The same skeletons as Skeleton3D on both sides.
  Skeleton3D truth;
  for (int j = 0; j < kJointCount; ++j) {
    truth.valid[j] = located[j].has_value();
    if (truth.valid[j]) truth.joints[j] = *located[j];
  }
  EXPECT_NEAR(compareSkeletons(fused, truth).sideFree(), 0.05, 1e-12);
}

}  // namespace
}  // namespace mvreid
