// Evidence of facing against closed-form geometry: a person standing at the origin facing +x
// (z up), cameras placed in front of, beside and above them.

#include "facing/facing_evidence.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "../fusion/synthetic_rig.hpp"

namespace mvreid {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

Eigen::Vector3d heading(double degrees) {
  const double a = degrees * M_PI / 180.0;
  return {std::cos(a), std::sin(a), 0.0};
}

// In front of the person at eye level, looking back at them: its image's right is the person's
// left (+y).
Camera frontCamera() { return test::lookAtCamera("front", {4, 0, 1.6}, {0, 0, 1.6}); }

FaceDetection face(FaceView view) {
  FaceDetection f;
  f.view = view;
  f.box = cv::Rect(300, 200, 40, 40);
  f.weight = 3.0;
  return f;
}

TEST(FaceEvidence, FrontalProfileAndThreeQuarterFacesPointWhereTheFaceIsTurned) {
  const Skeleton3D person = test::standingPerson();
  const Camera cam = frontCamera();
  FacingWeights w;
  w.face = 1.7;
  const auto frontal = faceEvidence({face(FaceView::Frontal)}, cam, "front", person, kUp, w);
  ASSERT_TRUE(frontal);
  EXPECT_EQ(frontal->cue, FacingCue::Face);
  EXPECT_EQ(frontal->view, "front");
  EXPECT_DOUBLE_EQ(frontal->weight, 1.7);
  EXPECT_LT((frontal->direction - heading(0)).norm(), 1e-9);
  // Turned towards the image's left, which is the person's right (-y): 65 degrees round.
  const auto left = faceEvidence({face(FaceView::ProfileLeft)}, cam, "front", person, kUp, w);
  ASSERT_TRUE(left);
  EXPECT_LT((left->direction - heading(-65)).norm(), 1e-9);
  // Both cascades on one face: three-quarters (35 degrees) towards the image's right.
  const auto threeQuarter = faceEvidence({face(FaceView::Frontal), face(FaceView::ProfileRight)}, cam, "front", person, kUp, w);
  ASSERT_TRUE(threeQuarter);
  EXPECT_LT((threeQuarter->direction - heading(35)).norm(), 1e-9);
  // A profile found both ways is a frontal face.
  const auto both = faceEvidence({face(FaceView::ProfileLeft), face(FaceView::ProfileRight)}, cam, "front", person, kUp, w);
  ASSERT_TRUE(both);
  EXPECT_LT((both->direction - heading(0)).norm(), 1e-9);
  EXPECT_FALSE(faceEvidence({}, cam, "front", person, kUp, w));
}

TEST(FaceEvidence, HeadRegionIsBetweenHeadTopAndNeck) {
  Skeleton2D s;
  s.joints[0] = {100, 50};
  s.joints[1] = {100, 130};
  s.valid[0] = s.valid[1] = true;
  const auto f = expectedFace(s);
  ASSERT_TRUE(f);
  EXPECT_DOUBLE_EQ(f->headLength, 80.0);
  EXPECT_LT((f->centre - Eigen::Vector2d(100, 90)).norm(), 1e-12);
  // A face box centred 40 px below: half a head length.
  EXPECT_DOUBLE_EQ(f->distance(cv::Rect(80, 110, 40, 40)), 0.5);
  s.valid[1] = false;
  EXPECT_FALSE(expectedFace(s));
}

FaceKeypoints keypoints(double nose, double leftEye, double rightEye, double leftEar, double rightEar) {
  FaceKeypoints k;
  k.confidence = {nose, leftEye, rightEye, leftEar, rightEar};
  return k;
}

TEST(KeypointEvidence, NoseAndEyesFaceTheCameraOneEarShowsThatSide) {
  const Skeleton3D person = test::standingPerson();
  const Camera cam = frontCamera();
  const auto front = keypointEvidence(keypoints(0.9, 0.8, 0.8, 0.5, 0.5), cam, "front", person, kUp);
  ASSERT_TRUE(front);
  EXPECT_LT((front->direction - heading(0)).norm(), 1e-9);
  // The nose and the left ear only: the camera sees the person's left side, so they face -y.
  const auto leftSide = keypointEvidence(keypoints(0.6, 0.05, 0.0, 0.7, 0.0), cam, "front", person, kUp);
  ASSERT_TRUE(leftSide);
  EXPECT_LT((leftSide->direction - heading(-90)).norm(), 1e-9);
  const auto rightSide = keypointEvidence(keypoints(0.6, 0.0, 0.05, 0.0, 0.7), cam, "front", person, kUp);
  ASSERT_TRUE(rightSide);
  EXPECT_LT((rightSide->direction - heading(90)).norm(), 1e-9);
  // Both ears and no face: the back of the head.
  const auto back = keypointEvidence(keypoints(0.0, 0.0, 0.0, 0.6, 0.6), cam, "front", person, kUp);
  ASSERT_TRUE(back);
  EXPECT_LT((back->direction - heading(180)).norm(), 1e-9);
  // Weak keypoints say nothing.
  EXPECT_FALSE(keypointEvidence(keypoints(0.2, 0.2, 0.2, 0.0, 0.0), cam, "front", person, kUp));
}

TEST(NoseEvidence, TheTriangulatedNoseAheadOfTheNeck) {
  const Rig rig = test::circleRig(3);
  const Skeleton3D person = test::standingPerson();
  // 12 cm in front of the neck and turned 30 degrees: the nose of a head turned that way.
  const Eigen::Vector3d nose = person.joints[static_cast<int>(Joint::Neck)] + 0.12 * heading(30) + Eigen::Vector3d(0, 0, 0.1);
  std::vector<std::optional<FaceKeypoints>> faces(3);
  for (int v : {0, 2}) {
    FaceKeypoints k;
    k.points[0] = projectPointUnchecked(rig.cameras[v], nose);
    k.confidence[0] = 0.9;
    faces[v] = k;
  }
  const auto e = noseEvidence(rig, faces, person, kUp);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->cue, FacingCue::Nose);
  EXPECT_LT((e->direction - heading(30)).norm(), 1e-6);
  // One view is not enough.
  faces[2].reset();
  EXPECT_FALSE(noseEvidence(rig, faces, person, kUp));
}

TEST(MotionEvidence, WalkingSpeedGrowsToItsWeight) {
  FacingWeights w;  // from 0.2 m/s, full at 0.6 m/s
  const auto e = motionEvidence({0.3, 0.4, 0.05}, kUp, w);
  ASSERT_TRUE(e);
  EXPECT_LT((e->direction - Eigen::Vector3d(0.6, 0.8, 0)).norm(), 1e-12);
  EXPECT_NEAR(e->weight, w.motion * (0.5 - 0.2) / (0.6 - 0.2), 1e-12);
  EXPECT_DOUBLE_EQ(motionEvidence({2.0, 0, 0}, kUp, w)->weight, w.motion);
  EXPECT_FALSE(motionEvidence({0.1, 0.1, 0}, kUp, w));
  EXPECT_FALSE(motionEvidence({0, 0, 1.0}, kUp, w));  // going up says nothing
}

}  // namespace
}  // namespace mvreid
