// The 2D ground truth's visibility: a person right behind another is occluded where the nearer
// one covers it; joints outside the image are unlabelled.

#include "synthetic/visibility.hpp"

#include <gtest/gtest.h>

#include "geometry/projection.hpp"
#include "support/look_at_camera.hpp"
#include "synthetic/walking_body.hpp"

namespace mvreid::synthetic {
namespace {

TEST(Visibility, TheNearerPersonHidesTheOneBehind) {
  Eigen::Matrix3d K;
  K << 400, 0, 319.5, 0, 400, 239.5, 0, 0, 1;
  const Camera cam = test::lookAtCamera("cam", {0, -4, 1.2}, {0, 0, 1.0}, K, 640, 480);
  std::vector<PersonSpec> people = demoPeople(3);
  // p1 1.5 m in front of the camera's target, p2 right behind it, p3 far outside the view.
  const Eigen::Vector2d at[] = {{0, -1.0}, {0, 1.5}, {12, 0}};
  std::vector<Primitive> prims;
  std::vector<Skeleton3D> skeletons;
  std::vector<std::string> ids;
  for (int i = 0; i < 3; ++i) {
    const Body body = walkingBody(people[i], PathState{at[i], {0, -1}, 0.0});  // walking towards the camera
    skeletons.push_back(body.skeleton);
    ids.push_back(people[i].id);
    for (Primitive& p : bodyPrimitives(people[i], body, i)) prims.push_back(std::move(p));
  }
  const PaintedView view = paintPrimitives(cam, prims, cv::Mat(480, 640, CV_8UC3, cv::Scalar(128, 128, 128)));
  const std::vector<PersonAnnotation> ann = annotateView(cam, 7, ids, skeletons, prims, view.labels);
  ASSERT_EQ(ann.size(), 2u);  // p3 has no joint in the image
  const PersonAnnotation& front = ann[0];
  const PersonAnnotation& back = ann[1];
  EXPECT_EQ(front.person, "p1");
  EXPECT_EQ(back.person, "p2");
  EXPECT_EQ(front.frameset, 7);
  EXPECT_EQ(front.camera, "cam");
  for (Joint j : {Joint::Neck, Joint::RightShoulder, Joint::LeftShoulder, Joint::RightHip, Joint::LeftHip}) {
    EXPECT_EQ(front.joints[static_cast<int>(j)].visibility, Visibility::Visible) << jointName(static_cast<int>(j));
    EXPECT_EQ(back.joints[static_cast<int>(j)].visibility, Visibility::Occluded) << jointName(static_cast<int>(j));
  }
  // Every labelled joint is where the camera projects it.
  for (std::size_t p = 0; p < ann.size(); ++p)
    for (int j = 0; j < kJointCount; ++j) {
      const Eigen::Vector2d px = *projectPoint(cam, skeletons[p].joints[j]);
      EXPECT_DOUBLE_EQ(ann[p].joints[j].x, px.x());
      EXPECT_DOUBLE_EQ(ann[p].joints[j].y, px.y());
    }
  // The front person's neck shows one of its primitives.
  const Eigen::Vector2d neck = *projectPoint(cam, skeletons[0].joints[static_cast<int>(Joint::Neck)]);
  EXPECT_GT(view.labels.at<std::uint16_t>(static_cast<int>(neck.y()), static_cast<int>(neck.x())), 0);
}

}  // namespace
}  // namespace mvreid::synthetic
