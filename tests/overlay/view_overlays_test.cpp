// What the studio draws over a frame-set, without Qt: people laid out in pixels of two views, so
// who each skeleton is and which joints lie beyond the detection radius are known in closed form.

#include "overlay/view_overlays.hpp"

#include <gtest/gtest.h>

#include "evaluation/pose_evaluation.hpp"
#include "support/figure_layout.hpp"

namespace mvreid {
namespace {

using test::annotationOf;
using test::standingFigure;

struct Scene {
  Dataset dataset;
  Annotations annotations;
  FusionResults run;
  Scene() {
    dataset.cameras = {"left", "right"};
    for (const auto& id : dataset.cameras) {
      Camera c;
      c.id = id;
      dataset.rig.cameras.push_back(c);
    }
    dataset.persons = {{"anna", ""}, {"bruno", ""}, {"carla", ""}};
    for (const auto& camera : dataset.cameras) {
      annotations.items.push_back(annotationOf(4, camera, "anna", standingFigure(100, 20)));
      annotations.items.push_back(annotationOf(4, camera, "bruno", standingFigure(300, 20)));
    }
    annotations.items.push_back(annotationOf(5, "left", "carla", standingFigure(500, 20)));
    // The run's views in the other order than the rig's.
    run.cameras = {"right", "left"};
    FrameSetFusionRecord record;
    record.frameset = 4;
    // Bruno fused with his wrist 40 px off in the left view (beyond R) and 10 px elsewhere.
    FusedPersonRecord bruno;
    bruno.person = 0;
    Skeleton2D left = standingFigure(300, 20), right = standingFigure(300, 20);
    for (auto& j : right.joints) j.x() += 10;
    left.joints[static_cast<std::size_t>(Joint::RightWrist)].x() += 40;
    bruno.pose.reprojected = {right, left};
    bruno.pose.skeleton.valid.fill(true);
    bruno.bestDetection = {std::nullopt, standingFigure(305, 20)};
    // Somebody nobody annotated, on track 7.
    FusedPersonRecord stranger;
    stranger.person = 1;
    stranger.track = 7;
    stranger.pose.reprojected = {standingFigure(700, 20), standingFigure(700, 20)};
    record.people = {bruno, stranger};
    run.framesets.push_back(record);
  }
  FrameSetOverlayInput input() const {
    FrameSetOverlayInput in;
    in.dataset = &dataset;
    in.annotations = &annotations;
    in.frameset = 4;
    in.person = "anna";
    in.run = &run;
    return in;
  }
};

TEST(ViewOverlays, PeopleInTheirIdentitiesAndFusedJointsAgainstTheRadius) {
  const Scene scene;
  const std::vector<ViewOverlays> views = frameSetOverlays(scene.input());
  ASSERT_EQ(views.size(), 2u);
  const ViewOverlays& left = views[0];
  // Bruno annotated (anna is the one being annotated: editable, not an overlay), bruno fused and
  // his best detection, the stranger.
  ASSERT_EQ(left.skeletons.size(), 4u);
  EXPECT_EQ(left.skeletons[0].kind, OverlayKind::GroundTruth);
  EXPECT_EQ(left.skeletons[0].identity, 1);
  const OverlaySkeleton& fused = left.skeletons[1];
  EXPECT_EQ(fused.kind, OverlayKind::Fused);
  EXPECT_EQ(fused.identity, 1);
  EXPECT_EQ(fused.source, 0);
  // The left view is the run's second.
  EXPECT_EQ(fused.skeleton.joints[static_cast<std::size_t>(Joint::RightWrist)].x(),
            standingFigure(300, 20).joints[static_cast<std::size_t>(Joint::RightWrist)].x() + 40);
  ASSERT_TRUE(fused.jointFar);
  for (int j = 0; j < kJointCount; ++j) EXPECT_EQ((*fused.jointFar)[static_cast<std::size_t>(j)], j == static_cast<int>(Joint::RightWrist)) << j;
  EXPECT_TRUE(left.jointsCompared);
  EXPECT_EQ(left.skeletons[2].kind, OverlayKind::Detection);
  EXPECT_TRUE(left.skeletons[2].dashed);
  EXPECT_EQ(left.skeletons[2].identity, 1);
  // Nobody: past the three persons by its track, no marks.
  EXPECT_EQ(left.skeletons[3].identity, 3 + 7);
  EXPECT_EQ(left.skeletons[3].track, std::optional<int>(7));
  EXPECT_FALSE(left.skeletons[3].jointFar);
  ASSERT_TRUE(left.annotation);
  EXPECT_EQ(left.annotation->person, "anna");
  EXPECT_EQ(left.annotationIdentity, 0);
  // Right view: 10 px everywhere, within R.
  const OverlaySkeleton& fusedRight = views[1].skeletons[1];
  ASSERT_TRUE(fusedRight.jointFar);
  for (bool far : *fusedRight.jointFar) EXPECT_FALSE(far);
  EXPECT_LT(10.0, kDetectionRadiusPx);
  EXPECT_EQ(views[1].skeletons.size(), 3u);  // no best detection there
}

TEST(ViewOverlays, CandidatesUnderTheRestAndProposalsInTheirViews) {
  const Scene scene;
  FrameSetOverlayInput in = scene.input();
  in.run = nullptr;
  std::vector<ViewCandidateSet> candidates(2);
  for (int i = 0; i < 3; ++i) {
    PoseCandidate c;
    c.skeleton = standingFigure(100.0 * i, 0);
    candidates[0].candidates.push_back(c);
  }
  candidates[0].owner = {"carla", "bruno", "anna"};
  candidates[1].candidates = candidates[0].candidates;  // a real detector's: nobody's
  in.candidates = &candidates;
  JointProposal proposal;
  proposal.camera = 1;
  proposal.joint = 3;
  in.proposals = {proposal};
  const auto views = frameSetOverlays(in);
  ASSERT_EQ(views[0].skeletons.size(), 4u);
  // The last candidate lowest, each in its owner's identity; then bruno's annotation.
  EXPECT_EQ(views[0].skeletons[0].identity, 0);
  EXPECT_EQ(views[0].skeletons[1].identity, 1);
  EXPECT_EQ(views[0].skeletons[2].identity, 2);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(views[0].skeletons[static_cast<std::size_t>(i)].kind, OverlayKind::Candidates);
  EXPECT_EQ(views[0].skeletons[0].skeleton.joints[0].x(), 200.0);
  EXPECT_EQ(views[0].skeletons[3].kind, OverlayKind::GroundTruth);
  EXPECT_EQ(views[1].skeletons[0].identity, kNoIdentity);
  EXPECT_FALSE(views[0].jointsCompared);
  EXPECT_TRUE(views[0].proposals.empty());
  ASSERT_EQ(views[1].proposals.size(), 1u);
  EXPECT_EQ(views[1].proposals[0].joint, 3);
}

TEST(ViewOverlays, SceneAndPickedDetectionAgreeWithTheViews) {
  Scene scene;
  GroundTruth3D truth;
  truth.poses.push_back({4, "bruno", {}});
  truth.poses.push_back({5, "anna", {}});
  const auto skeletons = frameSetSceneSkeletons(scene.input(), truth);
  ASSERT_EQ(skeletons.size(), 3u);
  EXPECT_TRUE(skeletons[0].groundTruth);
  EXPECT_EQ(skeletons[0].identity, 1);
  EXPECT_EQ(skeletons[1].identity, 1);  // fused bruno, as in the views
  EXPECT_FALSE(skeletons[1].groundTruth);
  EXPECT_EQ(skeletons[2].identity, 10);

  // A fused person picked in the right view brings its reprojection in each view of the rig.
  const auto views = frameSetOverlays(scene.input());
  const PickedSkeleton picked = pickedDetection(scene.input(), 1, views[1].skeletons[1]);
  EXPECT_EQ(picked.frameset, 4);
  EXPECT_EQ(picked.camera, 1u);
  ASSERT_EQ(picked.everyView.size(), 2u);
  ASSERT_TRUE(picked.everyView[0] && picked.everyView[1]);
  EXPECT_EQ(picked.everyView[0]->joints[0].x(), scene.run.framesets[0].people[0].pose.reprojected[1].joints[0].x());
  EXPECT_EQ(picked.everyView[1]->joints[0].x(), scene.run.framesets[0].people[0].pose.reprojected[0].joints[0].x());
  // A best detection is its own view's only.
  const PickedSkeleton single = pickedDetection(scene.input(), 0, views[0].skeletons[2]);
  EXPECT_TRUE(single.everyView.empty());
  EXPECT_EQ(single.skeleton.joints[0].x(), 305.0);
}

}  // namespace
}  // namespace mvreid
