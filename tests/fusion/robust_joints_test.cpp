// Per-joint robustness: one view's wrong ankle (e.g. put on the knee when the legs leave the
// image) is left out of that joint's triangulation only.

#include <random>

#include <gtest/gtest.h>

#include "fusion/pose_fusion.hpp"
#include "fusion/synthetic_rig.hpp"

namespace mvreid {
namespace {

using test::circleRig;
using test::jitter;
using test::projectSkeleton;
using test::standingPerson;

TEST(RobustJoints, LeavesOutTheViewThatDominatesOneJoint) {
  const Rig rig = circleRig(4);
  const Skeleton3D truth = standingPerson();
  std::mt19937 rng(5);
  std::vector<ViewCandidates> cands(4);
  const int ankle = static_cast<int>(Joint::LeftAnkle), knee = static_cast<int>(Joint::LeftKnee);
  for (int v = 0; v < 4; ++v) {
    PoseCandidate c;
    c.skeleton = jitter(projectSkeleton(rig.cameras[v], truth), 1.0, rng);
    if (v == 1) c.skeleton.joints[ankle] = c.skeleton.joints[knee];  // the wrong ankle
    cands[v].push_back(c);
  }
  FusionOptions o;
  o.method = FusionMethod::BestDetections;
  const FusedPose plain = fusePose(rig, cands, o);
  o.robustJoints = true;
  const FusedPose robust = fusePose(rig, cands, o);
  const double plainErr = (plain.skeleton.joints[ankle] - truth.joints[ankle]).norm();
  const double robustErr = (robust.skeleton.joints[ankle] - truth.joints[ankle]).norm();
  EXPECT_GT(plainErr, 0.05);
  EXPECT_LT(robustErr, 0.02);
  EXPECT_LT(robustErr, 0.2 * plainErr);
  // Every view stays in use and the wrong view is still measured against the ankle.
  EXPECT_EQ(robust.usedViewCount(), 4);
  EXPECT_GT(robust.errorPx[1][ankle], 20.0);
  // The other joints are triangulated as before.
  for (int j = 0; j < kJointCount; ++j) {
    if (j != ankle) {
      EXPECT_LT((robust.skeleton.joints[j] - plain.skeleton.joints[j]).norm(), 1e-9) << j;
    }
  }
  // With clean views nothing changes.
  cands[1][0].skeleton = jitter(projectSkeleton(rig.cameras[1], truth), 1.0, rng);
  const FusedPose cleanPlain = fusePose(rig, cands, {.method = FusionMethod::BestDetections});
  const FusedPose cleanRobust = fusePose(rig, cands, {.method = FusionMethod::BestDetections, .robustJoints = true});
  for (int j = 0; j < kJointCount; ++j)
    EXPECT_LT((cleanRobust.skeleton.joints[j] - cleanPlain.skeleton.joints[j]).norm(), 1e-9) << j;
}

TEST(RobustJoints, OptionIsRecordedInTheResults) {
  FusionOptions o;
  EXPECT_FALSE(fusionOptionsToJson(o).contains("robust_joints"));
  o.robustJoints = true;
  EXPECT_TRUE(fusionOptionsToJson(o)["robust_joints"].get<bool>());
}

}  // namespace
}  // namespace mvreid
