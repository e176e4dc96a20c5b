#include "annotation/joint_proposals.hpp"

#include <gtest/gtest.h>

#include "annotation/annotation_fixture.hpp"
#include "calibration/calibration_io.hpp"
#include "support/test_support.hpp"

namespace mvreid {
namespace {

void mark(Annotations& a, const Rig& rig, int frameset, std::size_t c, const std::string& person, const Skeleton3D& s,
          int joint, Eigen::Vector2d offset = Eigen::Vector2d::Zero()) {
  const Eigen::Vector2d px = test::seen(rig, c, s, joint) + offset;
  setJoint(a, frameset, rig.cameras[c].id, person, joint, {px.x(), px.y(), Visibility::Visible});
}

TEST(JointProposals, TwoMarkedViewsProposeTheProjectionElsewhere) {
  const Dataset d = test::annotationDataset();
  const Skeleton3D s = test::standingSkeleton();
  Annotations a;
  for (int j = 0; j < kJointCount; ++j)
    for (std::size_t c : {0u, 1u}) mark(a, d.rig, 10, c, "A", s, j);
  mark(a, d.rig, 10, 2, "A", s, 0);  // the head is marked in a third view too

  const auto props = proposeJoints(d.rig, a, 10, "A");
  // Every joint in views 2 and 3, but the head only in view 3.
  ASSERT_EQ(props.size(), 2u * kJointCount - 1);
  for (const JointProposal& p : props) {
    EXPECT_TRUE(p.camera == 3 || (p.camera == 2 && p.joint != 0)) << p.camera << " " << p.joint;
    // Exact marks: the proposal is the projection of the true point, with no error.
    EXPECT_LT((p.pixel - test::seen(d.rig, p.camera, s, p.joint)).norm(), 1e-6);
    EXPECT_LT(p.errorPx, 1e-6);
    EXPECT_EQ(p.views, p.joint == 0 ? 3 : 2);
    EXPECT_EQ(p.fromFrameSet, 10);
    EXPECT_FALSE(p.warning);
  }
  // Ordered by joint, then camera.
  for (std::size_t i = 1; i < props.size(); ++i)
    EXPECT_TRUE(props[i - 1].joint < props[i].joint ||
                (props[i - 1].joint == props[i].joint && props[i - 1].camera < props[i].camera));
  // Someone else, or a single marked view, proposes nothing.
  EXPECT_TRUE(proposeJoints(d.rig, a, 10, "B").empty());
  Annotations one;
  mark(one, d.rig, 10, 0, "A", s, 4);
  EXPECT_TRUE(proposeJoints(d.rig, one, 10, "A").empty());
}

TEST(JointProposals, DisagreeingMarksWarn) {
  const Dataset d = test::annotationDataset();
  const Skeleton3D s = test::standingSkeleton();
  Annotations a;
  const int wrist = static_cast<int>(Joint::RightWrist);
  // Two views agree; the third has the left wrist marked as the right one. (With two views
  // alone a mistake along the epipolar line cannot show: the rays still meet.)
  mark(a, d.rig, 10, 0, "A", s, wrist);
  mark(a, d.rig, 10, 1, "A", s, wrist);
  const Eigen::Vector2d wrong = test::seen(d.rig, 2, s, static_cast<int>(Joint::LeftWrist));
  setJoint(a, 10, d.rig.cameras[2].id, "A", wrist, {wrong.x(), wrong.y(), Visibility::Visible});
  ProposalOptions options;
  options.warningPx = 10.0;
  const auto props = proposeJoints(d.rig, a, 10, "A", options);
  ASSERT_EQ(props.size(), 1u);
  EXPECT_EQ(props.front().camera, 3u);
  EXPECT_GT(props.front().errorPx, 10.0);
  EXPECT_TRUE(props.front().warning);
  options.warningPx = props.front().errorPx + 1.0;
  EXPECT_FALSE(proposeJoints(d.rig, a, 10, "A", options).front().warning);
}

TEST(JointProposals, CarriedForwardFromThePreviousFrameSet) {
  const Dataset d = test::annotationDataset();
  const Skeleton3D before = test::standingSkeleton(0.1, -0.2);
  const Skeleton3D now = test::standingSkeleton(0.3, -0.1);
  Annotations a;
  for (int j = 0; j < kJointCount; ++j)
    for (std::size_t c : {0u, 1u}) mark(a, d.rig, 10, c, "A", before, j);
  // In the next frame-set only the head is marked, in two views, and the neck in one.
  for (std::size_t c : {2u, 3u}) mark(a, d.rig, 11, c, "A", now, 0);
  mark(a, d.rig, 11, 3, "A", now, 1);
  EXPECT_EQ(proposeJoints(d.rig, a, 11, "A").size(), 2u);  // the head in views 0 and 1

  ProposalOptions carry;
  carry.carryFrom = 10;
  const auto props = proposeJoints(d.rig, a, 11, "A", carry);
  for (const JointProposal& p : props) {
    const bool own = p.joint == 0;
    EXPECT_EQ(p.fromFrameSet, own ? 11 : 10);
    EXPECT_LT((p.pixel - test::seen(d.rig, p.camera, own ? now : before, p.joint)).norm(), 1e-6);
  }
  // Head: 2 views; neck: 3 views (not the one where it is marked); the rest: 4 views.
  EXPECT_EQ(props.size(), 2u + 3u + 4u * (kJointCount - 2));
}

TEST(JointProposals, OnlyOnTheImageAndNotInSkippedViews) {
  Dataset d = test::annotationDataset();
  const Skeleton3D s = test::standingSkeleton();
  Annotations a;
  for (std::size_t c : {0u, 1u}) mark(a, d.rig, 10, c, "A", s, 0);
  // Camera 2's image is cut just left of where the head projects: nothing to propose there.
  const Eigen::Vector2d head2 = test::seen(d.rig, 2, s, 0);
  d.rig.cameras[2].width = static_cast<int>(head2.x()) - 1;
  ProposalOptions options;
  options.skipView = [](std::size_t c) { return c == 3; };
  EXPECT_TRUE(proposeJoints(d.rig, a, 10, "A", options).empty());
  options.skipView = nullptr;
  const auto props = proposeJoints(d.rig, a, 10, "A", options);
  ASSERT_EQ(props.size(), 1u);
  EXPECT_EQ(props.front().camera, 3u);
}

// The Panoptic studio's own calibration (distortion, centimetres): a point in the dome seen in
// two HD views is proposed in the other three where the calibration projects it.
TEST(JointProposals, PanopticCalibration) {
  MVREID_SHARED_FILE(file, "data/panoptic-demo/camera_parameters.json");
  CalibrationReadOptions options;
  options.cameras = {"00_03", "00_06", "00_12", "00_13", "00_23"};
  const Rig rig = readRig(file, options);
  ASSERT_EQ(rig.cameras.size(), 5u);
  // The world frame's origin is near the floor's centre; y points down.
  const Eigen::Vector3d point(0.2, -1.2, 0.3);
  Annotations a;
  for (std::size_t c : {0u, 2u}) {
    const auto px = projectPoint(rig.cameras[c], point);
    ASSERT_TRUE(px && insideImage(rig.cameras[c], px->x(), px->y()));
    setJoint(a, 0, rig.cameras[c].id, "A", 0, {px->x(), px->y(), Visibility::Visible});
  }
  const auto props = proposeJoints(rig, a, 0, "A");
  int checked = 0;
  for (std::size_t c : {1u, 3u, 4u}) {
    const auto px = projectPoint(rig.cameras[c], point);
    if (!px || !insideImage(rig.cameras[c], px->x(), px->y())) continue;
    const auto it = std::find_if(props.begin(), props.end(), [c](const JointProposal& p) { return p.camera == c; });
    ASSERT_NE(it, props.end()) << rig.cameras[c].id;
    EXPECT_LT((it->pixel - *px).norm(), 1e-4) << rig.cameras[c].id;
    ++checked;
  }
  EXPECT_EQ(checked, 3);
  EXPECT_EQ(props.size(), 3u);
}

}  // namespace
}  // namespace mvreid
