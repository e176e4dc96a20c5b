// Deciding the facing of a frame-set's people from their candidates' face keypoints, on a
// synthetic rig: a person facing +x fused with left and right exchanged (as a flip-aware fusion
// may), seen with their nose and eyes by the cameras in front of them.

#include "facing/frameset_facing.hpp"

#include <gtest/gtest.h>

#include "../fusion/synthetic_rig.hpp"
#include "facing/facing_decision.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

struct Scene {
  Rig rig = test::circleRig(4);
  std::vector<ViewCandidates> candidates;
  FrameSetFusionRecord record;
};

// Every camera's candidate is the person's projection mirrored; the ones in front of the person
// (x > 0) see the face, its nose 12 cm ahead of the neck.
Scene mirroredScene() {
  Scene s;
  const Skeleton3D person = test::standingPerson();
  std::vector<Skeleton2D> observed;
  for (const Camera& c : s.rig.cameras) {
    PoseCandidate cand;
    cand.skeleton = test::projectSkeleton(c, person).mirrored();
    FaceKeypoints face;
    const bool front = c.centre().x() > 0;
    face.confidence = {front ? 0.9 : 0.0, front ? 0.8 : 0.0, front ? 0.8 : 0.0, 0.6, 0.6};
    face.points[static_cast<int>(FacePoint::Nose)] = projectPointUnchecked(c, Eigen::Vector3d(0.12, 0.0, 1.58));
    cand.face = face;
    s.candidates.push_back({cand});
    observed.push_back(cand.skeleton);
  }
  FusedPersonRecord p;
  p.pose = triangulateSkeletons(s.rig, observed);
  p.pose.chosen.assign(s.rig.cameras.size(), CandidateChoice{0, false, false});
  s.record.people.push_back(p);
  return s;
}

TEST(FrameSetFacing, FaceKeypointsPutAMirroredPersonRight) {
  Scene s = mirroredScene();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  ASSERT_LT(facingDirection(s.record.people[0].pose.skeleton, up)->x(), -0.99);  // fused facing backwards
  const FrameSetFacing facing(facingOptionsFromName("keypoints"));
  EXPECT_FALSE(facing.findsFaces());
  facing.decide(s.record, s.rig, s.rig.ids(), s.candidates, {}, up);
  const FusedPersonRecord& p = s.record.people[0];
  ASSERT_TRUE(p.facing);
  EXPECT_TRUE(p.facing->swapped);
  EXPECT_GT(p.facing->direction.x(), 0.99);
  EXPECT_GT(facingDirection(p.pose.skeleton, up)->x(), 0.99);
  EXPECT_GT(p.facing->confidence, 0.9);
  // The person's right shoulder is on their right (-y) again, and each candidate is marked as
  // having entered mirrored.
  EXPECT_LT(p.pose.skeleton.joints[static_cast<int>(Joint::RightShoulder)].y(), -0.15);
  for (const CandidateChoice& c : p.pose.chosen) EXPECT_TRUE(c.mirrored);
  // Evidence: the cameras in front see nose and eyes, the ones behind both ears and no face, and
  // the nose triangulates ahead of the neck: all of it towards the person's front half (the
  // cameras stand 17, 107, 197 and 287 degrees round from it).
  int nose = 0, keypoints = 0;
  for (const FacingEvidence& e : p.facing->evidence) {
    nose += e.cue == FacingCue::Nose;
    keypoints += e.cue == FacingCue::Keypoints;
    EXPECT_GT(e.direction.x(), 0.25) << facingCueName(e.cue) << " " << e.view << " " << e.detail;
  }
  EXPECT_EQ(keypoints, 4);
  EXPECT_EQ(nose, 1);

  // Without cues nothing is decided.
  Scene none = mirroredScene();
  FrameSetFacing(facingOptionsFromName("none")).decide(none.record, none.rig, none.rig.ids(), none.candidates, {}, up);
  EXPECT_FALSE(none.record.people[0].facing);
  EXPECT_LT(facingDirection(none.record.people[0].pose.skeleton, up)->x(), -0.99);
}

TEST(FrameSetFacing, SwappingAPersonReversesItsFacing) {
  Scene s = mirroredScene();
  FusedPersonRecord p = s.record.people[0];
  p.interpolated[static_cast<int>(Joint::LeftKnee)] = true;
  PersonFacing f;
  f.direction = Eigen::Vector3d(-1, 0, 0);
  f.swapped = false;
  p.facing = f;
  swapPersonSides(p);
  EXPECT_TRUE(p.interpolated[static_cast<int>(Joint::RightKnee)]);
  EXPECT_FALSE(p.interpolated[static_cast<int>(Joint::LeftKnee)]);
  EXPECT_EQ(p.facing->direction, Eigen::Vector3d(1, 0, 0));
  EXPECT_TRUE(p.facing->swapped);
  EXPECT_EQ(p.pose.skeleton.joints[static_cast<int>(Joint::RightHip)], s.record.people[0].pose.skeleton.joints[static_cast<int>(Joint::LeftHip)]);
}

TEST(FacingOptions, CuesByName) {
  EXPECT_EQ(facingCuesName(facingOptionsFromName("all")), "all");
  EXPECT_EQ(facingCuesName(facingOptionsFromName("none")), "none");
  const FacingOptions o = facingOptionsFromName("motion,faces");
  EXPECT_TRUE(o.faces);
  EXPECT_FALSE(o.keypoints);
  EXPECT_TRUE(o.motion);
  EXPECT_EQ(facingCuesName(o), "faces,motion");
  EXPECT_EQ(facingCuesName(facingOptionsFromName("faces,keypoints,motion")), "all");
  const std::string message = test::errorText([] { facingOptionsFromName("faces,smell"); });
  EXPECT_NE(message.find("facing"), std::string::npos) << message;
  EXPECT_NE(message.find("faces,smell"), std::string::npos) << message;
  EXPECT_THROW(facingOptionsFromName(""), Error);
}

}  // namespace
}  // namespace mvreid
