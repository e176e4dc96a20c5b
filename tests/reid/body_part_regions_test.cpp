// Each joint described by its own part of the body: the person's pixels split by nearest bone half.

#include "reid/body_part_regions.hpp"

#include <gtest/gtest.h>

#include "geometry/projection.hpp"
#include "support/look_at_camera.hpp"

namespace mvreid {
namespace {

Skeleton3D standing() {
  const double h[kJointCount] = {1.75, 1.50, 1.45, 1.15, 0.90, 1.45, 1.15, 0.90, 0.95, 0.50, 0.08, 0.95, 0.50, 0.08};
  const double side[kJointCount] = {0, 0, -0.2, -0.25, -0.27, 0.2, 0.25, 0.27, -0.1, -0.1, -0.1, 0.1, 0.1, 0.1};
  Skeleton3D s;
  for (int j = 0; j < kJointCount; ++j) {
    s.joints[static_cast<std::size_t>(j)] = Eigen::Vector3d(side[j], 0, h[j]);
    s.valid[static_cast<std::size_t>(j)] = true;
  }
  return s;
}

Camera camera(double distance) {
  Eigen::Matrix3d K;
  K << 900, 0, 400, 0, 900, 300, 0, 0, 1;
  return test::lookAtCamera("c", Eigen::Vector3d(0, -distance, 1.0), Eigen::Vector3d(0, 0, 1.0), K, 800, 600);
}

TEST(BodyPartRegions, SplitThePersonsPixelsAmongTheJoints) {
  const Camera cam = camera(5.0);
  const Skeleton3D s = standing();
  const cv::Mat visible = renderBodies(cam, {s}).visibleMask(0);
  const auto kps = bodyPartKeypoints(cam, s, visible, {}, 1);
  ASSERT_EQ(kps.size(), 14u);
  int total = 0;
  cv::Mat covered = cv::Mat::zeros(visible.size(), CV_8U);
  for (const JointKeypoint& kp : kps) {
    EXPECT_EQ(kp.mask.size(), kp.patch.size());
    total += cv::countNonZero(kp.mask);
    covered(kp.patch) |= kp.mask;
    EXPECT_NEAR(kp.size * kp.size, cv::countNonZero(kp.mask), 1e-3 * kp.size * kp.size) << kp.joint;
  }
  // A partition: every visible pixel in exactly one joint's part.
  EXPECT_EQ(total, cv::countNonZero(visible));
  EXPECT_EQ(cv::countNonZero(covered), total);
  // Each part sits on its joint's limb: the ankle's centre below the knee's, the left wrist's
  // right of the right wrist's (the camera faces the person's front: the person's left is image right).
  const auto centre = [&](Joint j) { return kps[static_cast<std::size_t>(j)].center; };
  EXPECT_GT(centre(Joint::RightAnkle).y, centre(Joint::RightKnee).y);
  EXPECT_GT(centre(Joint::LeftWrist).x, centre(Joint::RightWrist).x);
  EXPECT_LT(centre(Joint::Head).y, centre(Joint::Neck).y);
  // The head's part holds the projected head joint.
  const Eigen::Vector2d head = *projectPoint(cam, s.joints[0]);
  const JointKeypoint& hk = kps[0];
  const cv::Point hp(static_cast<int>(std::lround(head.x())), static_cast<int>(std::lround(head.y())));
  ASSERT_TRUE(hk.patch.contains(hp));
  EXPECT_NE(hk.mask.at<uchar>(hp - hk.patch.tl()), 0);
}

TEST(BodyPartRegions, SizedByTheSkeletonNotByTheImage) {
  // Twice as far, every part has a quarter of the pixels (the same part of the body).
  const Skeleton3D s = standing();
  const Camera nearCam = camera(4.0), farCam = camera(8.0);
  const auto near = bodyPartKeypoints(nearCam, s, renderBodies(nearCam, {s}).visibleMask(0), {}, 1);
  const auto far = bodyPartKeypoints(farCam, s, renderBodies(farCam, {s}).visibleMask(0), {}, 1);
  ASSERT_EQ(near.size(), far.size());
  for (std::size_t i = 0; i < near.size(); ++i)
    EXPECT_NEAR(far[i].size / near[i].size, 0.5, 0.08) << near[i].joint;
}

TEST(BodyPartRegions, LeftOutAndTooSmallJointsGiveNothing) {
  const Camera cam = camera(5.0);
  const Skeleton3D s = standing();
  const cv::Mat visible = renderBodies(cam, {s}).visibleMask(0);
  PerJoint<bool> leaveOut{};
  leaveOut[static_cast<std::size_t>(Joint::LeftKnee)] = true;
  const auto kps = bodyPartKeypoints(cam, s, visible, {}, 1, leaveOut);
  EXPECT_EQ(kps.size(), 13u);
  for (const JointKeypoint& kp : kps) EXPECT_NE(kp.joint, static_cast<int>(Joint::LeftKnee));
  // Only the upper half of the image visible: no feet.
  cv::Mat upper = visible.clone();
  upper.rowRange(300, 600).setTo(0);
  for (const JointKeypoint& kp : bodyPartKeypoints(cam, s, upper, {}, 25)) {
    EXPECT_NE(kp.joint, static_cast<int>(Joint::RightAnkle));
    EXPECT_NE(kp.joint, static_cast<int>(Joint::LeftAnkle));
  }
  EXPECT_TRUE(bodyPartKeypoints(cam, s, cv::Mat::zeros(visible.size(), CV_8U)).empty());
}

}  // namespace
}  // namespace mvreid
