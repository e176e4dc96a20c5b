#include "features/joint_keypoints.hpp"

#include <gtest/gtest.h>

namespace mvreid {
namespace {

Skeleton2D standing(double x, double top, double height) {
  Skeleton2D s;
  for (int j = 0; j < kJointCount; ++j) {
    s.joints[j] = Eigen::Vector2d(x + (j % 3 - 1) * 0.1 * height, top + height * j / (kJointCount - 1.0));
    s.valid[j] = true;
  }
  return s;
}

TEST(JointKeypoints, PatchFollowsPersonScale) {
  KeypointOptions o;
  o.patchFraction = 0.1;
  const auto near = jointKeypoints(standing(300, 10, 400), cv::Size(640, 480), o);
  const auto far = jointKeypoints(standing(300, 10, 100), cv::Size(640, 480), o);
  ASSERT_EQ(near.size(), 14u);
  ASSERT_EQ(far.size(), 14u);
  EXPECT_FLOAT_EQ(near[5].size, 40.f);
  EXPECT_FLOAT_EQ(far[5].size, 10.f);
  EXPECT_EQ(near[5].patch.width, 40);
  EXPECT_NEAR(near[5].patch.x + near[5].patch.width / 2.0, near[5].center.x, 1.0);
}

TEST(JointKeypoints, InvisibleAndOutsideJointsGiveNothing) {
  Skeleton2D s = standing(100, 0, 200);
  s.valid[3] = false;
  s.joints[7] = Eigen::Vector2d(-3, 50);     // left of the image
  s.joints[9] = Eigen::Vector2d(50, 120.6);  // below a 120-row image
  const auto kps = jointKeypoints(s, cv::Size(160, 120));
  for (const auto& kp : kps) {
    EXPECT_NE(kp.joint, 3);
    EXPECT_NE(kp.joint, 7);
    EXPECT_NE(kp.joint, 9);
    EXPECT_GE(kp.center.y, -0.5f);
    EXPECT_LT(kp.center.y, 119.5f);
  }
}

TEST(JointKeypoints, PatchesClippedAtBorders) {
  Skeleton2D s = standing(2, 0, 300);
  const auto kps = jointKeypoints(s, cv::Size(100, 100));
  ASSERT_FALSE(kps.empty());
  for (const auto& kp : kps) {
    EXPECT_GE(kp.patch.x, 0);
    EXPECT_GE(kp.patch.y, 0);
    EXPECT_LE(kp.patch.x + kp.patch.width, 100);
    EXPECT_LE(kp.patch.y + kp.patch.height, 100);
    EXPECT_GT(kp.patch.area(), 0);
  }
  EXPECT_LT(kps[0].patch.width, static_cast<int>(kps[0].size));  // neck at x = 2: its 45 px patch is clipped
}

}  // namespace
}  // namespace mvreid
