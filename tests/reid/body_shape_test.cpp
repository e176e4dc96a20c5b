// The body around a 3D skeleton in a view: its pixels, who is in front, which joints are hidden.

#include "reid/body_shape.hpp"

#include <gtest/gtest.h>

#include "geometry/projection.hpp"
#include "support/look_at_camera.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

// A person standing at (x, y) on the floor z = 0, facing -y, 1.75 m tall.
Skeleton3D standingAt(double x, double y) {
  const double h[kJointCount] = {1.75, 1.50, 1.45, 1.15, 0.90, 1.45, 1.15, 0.90, 0.95, 0.50, 0.08, 0.95, 0.50, 0.08};
  const double side[kJointCount] = {0, 0, -0.2, -0.25, -0.27, 0.2, 0.25, 0.27, -0.1, -0.1, -0.1, 0.1, 0.1, 0.1};
  Skeleton3D s;
  for (int j = 0; j < kJointCount; ++j) {
    s.joints[static_cast<std::size_t>(j)] = Eigen::Vector3d(x + side[j], y, h[j]);
    s.valid[static_cast<std::size_t>(j)] = true;
  }
  return s;
}

Camera frontCamera() {
  Eigen::Matrix3d K;
  K << 800, 0, 320, 0, 800, 240, 0, 0, 1;
  return test::lookAtCamera("front", Eigen::Vector3d(0, -6, 1.2), Eigen::Vector3d(0, 0, 1.0), K, 640, 480);
}

TEST(BodyShape, CapsulesFollowTheBonesWithTheirRadii) {
  BodyShapeOptions o;
  o.scale = 2.0;
  const auto capsules = bodyCapsules(standingAt(0, 0), o);
  // Head, 5 torso edges, 2 upper arms, 2 forearms, 2 thighs, 2 shanks, 2 hands, 2 shoes.
  ASSERT_EQ(capsules.size(), 18u);
  EXPECT_DOUBLE_EQ(capsules[0].radius, 2.0 * o.headRadius);
  EXPECT_EQ(capsules[0].jointA, static_cast<int>(Joint::Head));
  EXPECT_EQ(capsules[0].jointB, static_cast<int>(Joint::Neck));
  // The shoe continues the shank past the ankle by footLength * scale.
  const BodyCapsule& shoe = capsules.back();
  EXPECT_EQ(shoe.jointA, static_cast<int>(Joint::LeftAnkle));
  EXPECT_EQ(shoe.jointB, shoe.jointA);
  EXPECT_NEAR((shoe.b - shoe.a).norm(), 2.0 * o.footLength, 1e-12);
  EXPECT_NEAR(shoe.b.z(), 0.08 - 2.0 * o.footLength, 1e-12);
  // An invalid joint drops its bones only.
  Skeleton3D noElbow = standingAt(0, 0);
  noElbow.valid[static_cast<std::size_t>(Joint::RightElbow)] = false;
  EXPECT_EQ(bodyCapsules(noElbow).size(), 15u);  // upper arm, forearm and hand gone
  BodyShapeOptions bad;
  bad.scale = 0;
  EXPECT_THROW(checkBodyShapeOptions(bad), Error);
  bad = {};
  bad.thighRadius = -0.1;
  EXPECT_THROW(checkBodyShapeOptions(bad), Error);
  EXPECT_NO_THROW(checkBodyShapeOptions({}));
}

TEST(BodyShape, TheBodyCoversItsJointsAndTheWidthOfItsLimbs) {
  const Camera cam = frontCamera();
  const Skeleton3D s = standingAt(0, 0);
  BodyShapeOptions o;
  o.scale = 1.0;
  const BodiesInView bodies = renderBodies(cam, {s}, o);
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::Vector2d p = *projectPoint(cam, s.joints[static_cast<std::size_t>(j)]);
    EXPECT_EQ(bodies.owner.at<short>(static_cast<int>(std::lround(p.y())), static_cast<int>(std::lround(p.x()))), 0) << j;
  }
  // Across the right shank half-way down: 2 * radius * f / depth pixels wide (depth 6 m); the
  // left shank starts 0.2 m (27 px) to the right, beyond the scanned stretch.
  const Eigen::Vector3d midShank = (s.joints[static_cast<std::size_t>(Joint::RightKnee)] +
                                    s.joints[static_cast<std::size_t>(Joint::RightAnkle)]) / 2.0;
  const Eigen::Vector2d m = *projectPoint(cam, midShank);
  const int row = static_cast<int>(std::lround(m.y()));
  int width = 0;
  for (int x = static_cast<int>(m.x()) - 30; x <= static_cast<int>(m.x()) + 13; ++x)
    width += bodies.owner.at<short>(row, x) == 0;
  EXPECT_NEAR(width, 2 * o.shankRadius * 800 / 6.0, 3.0);
  // Far from the person: nobody.
  EXPECT_EQ(bodies.owner.at<short>(10, 10), -1);
  EXPECT_EQ(cv::countNonZero(bodies.visibleMask(0)), cv::countNonZero(bodies.owner >= 0));
}

TEST(BodyShape, ThePersonInFrontHidesTheJointsBehind) {
  const Camera cam = frontCamera();
  // Person 1 stands 2 m nearer the camera, straight in front of person 0.
  const Skeleton3D back = standingAt(0, 0), front = standingAt(0, -2);
  const BodiesInView bodies = renderBodies(cam, {back, front}, {});
  const std::size_t neck = static_cast<std::size_t>(Joint::Neck);
  const Eigen::Vector2d p = *projectPoint(cam, back.joints[neck]);
  EXPECT_TRUE(bodies.hiddenByOther(0, p, depthInCamera(cam, back.joints[neck])));
  // The front person's own neck is not hidden, nor is anything outside the image.
  const Eigen::Vector2d q = *projectPoint(cam, front.joints[neck]);
  EXPECT_FALSE(bodies.hiddenByOther(1, q, depthInCamera(cam, front.joints[neck])));
  EXPECT_FALSE(bodies.hiddenByOther(0, Eigen::Vector2d(-50, 10), 1.0));
  // Moved 1.5 m aside, the front person no longer hides the back person's neck.
  const BodiesInView apart = renderBodies(cam, {back, standingAt(1.5, -2)}, {});
  EXPECT_FALSE(apart.hiddenByOther(0, p, depthInCamera(cam, back.joints[neck])));
  // The order of the skeletons does not matter: the nearer body wins.
  const BodiesInView swapped = renderBodies(cam, {front, back}, {});
  EXPECT_EQ(swapped.owner.at<short>(static_cast<int>(std::lround(p.y())), static_cast<int>(std::lround(p.x()))), 0);
}

}  // namespace
}  // namespace mvreid
