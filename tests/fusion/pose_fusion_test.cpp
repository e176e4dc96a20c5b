#include "fusion/pose_fusion.hpp"

#include <random>

#include <gtest/gtest.h>

#include "fusion/synthetic_rig.hpp"
#include "geometry/triangulation.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

using test::circleRig;
using test::jitter;
using test::projectSkeleton;
using test::standingPerson;

// Triangulates joint j from one skeleton per view with the geometry module's checked routine.
Eigen::Vector3d triangulateJoint(const Rig& rig, const std::vector<Skeleton2D>& views, int j) {
  std::vector<Observation> obs;
  for (std::size_t v = 0; v < views.size(); ++v) obs.push_back({v, views[v].joints[j], 1.0});
  const auto t = triangulate(rig, obs);
  EXPECT_TRUE(t) << t.failure;
  return t.point.value_or(Eigen::Vector3d::Zero());
}

TEST(PoseFusion, BestDetectionsTriangulatesTheHighestScoringCandidate) {
  const Rig rig = circleRig(3);
  const Skeleton3D truth = standingPerson();
  std::mt19937 rng(3);
  std::vector<ViewCandidates> cands(3);
  std::vector<Skeleton2D> best(3);
  for (int v = 0; v < 3; ++v) {
    const Skeleton2D exact = projectSkeleton(rig.cameras[v], truth);
    for (int i = 0; i < 4; ++i) {
      PoseCandidate c;
      c.skeleton = jitter(exact, 6.0, rng);
      c.score = (i == 2 - v % 2) ? 5.0 : -1.0 * i;  // the best is not the first in the list
      cands[v].push_back(c);
    }
    best[v] = cands[v][2 - v % 2].skeleton;
  }
  const FusedPose pose = fuseBestDetections(rig, cands);
  EXPECT_EQ(pose.method, FusionMethod::BestDetections);
  for (int v = 0; v < 3; ++v) EXPECT_EQ(pose.chosen[v].index, 2 - v % 2);
  for (int j = 0; j < kJointCount; ++j) {
    ASSERT_TRUE(pose.skeleton.valid[j]);
    EXPECT_LT((pose.skeleton.joints[j] - triangulateJoint(rig, best, j)).norm(), 1e-9) << j;
  }
  // Reprojection is the camera model applied to the 3D joints; errors are pixel distances.
  for (int v = 0; v < 3; ++v)
    for (int j = 0; j < kJointCount; ++j) {
      const Eigen::Vector2d p = projectPointUnchecked(rig.cameras[v], pose.skeleton.joints[j]);
      EXPECT_LT((pose.reprojected[v].joints[j] - p).norm(), 1e-9);
      EXPECT_NEAR(pose.errorPx[v][j], (p - best[v].joints[j]).norm(), 1e-9);
    }
}

TEST(PoseFusion, ClusterCentroidIsThePerJointMeanOfEq218) {
  ViewCandidates c(3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < kJointCount; ++j) {
      c[i].skeleton.joints[j] = Eigen::Vector2d(10.0 * i + j, 100.0 - 3.0 * i * i);
      c[i].skeleton.valid[j] = !(i == 2 && j == 4);  // one candidate misses the right wrist
    }
  const Skeleton2D m = clusterCentroid(c);
  for (int j = 0; j < kJointCount; ++j) {
    ASSERT_TRUE(m.valid[j]);
    if (j == 4) {
      EXPECT_NEAR(m.joints[j].x(), (0.0 + 10.0) / 2 + j, 1e-12);
      EXPECT_NEAR(m.joints[j].y(), (100.0 + 97.0) / 2, 1e-12);
    } else {
      EXPECT_NEAR(m.joints[j].x(), 10.0 + j, 1e-12);
      EXPECT_NEAR(m.joints[j].y(), (100.0 + 97.0 + 88.0) / 3, 1e-12);
    }
  }
}

TEST(PoseFusion, ClusterCentroidFusionTriangulatesTheCentroids) {
  const Rig rig = circleRig(4);
  const Skeleton3D truth = standingPerson(Eigen::Vector3d(0.3, -0.2, 0));
  std::mt19937 rng(5);
  std::vector<ViewCandidates> cands(4);
  std::vector<Skeleton2D> centroids(4);
  for (int v = 0; v < 4; ++v) {
    const Skeleton2D exact = projectSkeleton(rig.cameras[v], truth);
    Eigen::Vector2d sum[kJointCount];
    for (auto& s : sum) s.setZero();
    for (int i = 0; i < 5; ++i) {
      PoseCandidate c;
      c.skeleton = jitter(exact, 8.0, rng);
      c.score = -i;
      for (int j = 0; j < kJointCount; ++j) sum[j] += c.skeleton.joints[j];
      cands[v].push_back(c);
    }
    for (int j = 0; j < kJointCount; ++j) {
      centroids[v].joints[j] = sum[j] / 5.0;
      centroids[v].valid[j] = true;
    }
  }
  const FusedPose pose = fuseClusterCentroids(rig, cands);
  for (int v = 0; v < 4; ++v) EXPECT_TRUE(pose.chosen[v].centroid);
  for (int j = 0; j < kJointCount; ++j)
    EXPECT_LT((pose.skeleton.joints[j] - triangulateJoint(rig, centroids, j)).norm(), 1e-9) << j;
  // Averaging five candidates with 8 px noise (about 6 cm at 4 m) lands within a few centimetres.
  double sum = 0.0;
  for (int j = 0; j < kJointCount; ++j) sum += (pose.skeleton.joints[j] - truth.joints[j]).norm();
  EXPECT_LT(sum / kJointCount, 0.04);
}

TEST(PoseFusion, MreChoosesThePlantedTuple) {
  const Rig rig = circleRig(3);
  const Skeleton3D truth = standingPerson();
  std::mt19937 rng(11);
  const int planted[3] = {3, 0, 5};
  std::vector<ViewCandidates> cands(3);
  for (int v = 0; v < 3; ++v) {
    const Skeleton2D exact = projectSkeleton(rig.cameras[v], truth);
    for (int i = 0; i < 6; ++i) {
      PoseCandidate c;
      c.skeleton = i == planted[v] ? exact : jitter(exact, 12.0, rng);
      c.score = -i;
      cands[v].push_back(c);
    }
  }
  for (auto mode : {MreSearchMode::BruteForce, MreSearchMode::Pruned}) {
    const FusedPose pose = fuseMinimumReprojectionError(rig, cands, 0, false, mode);
    for (int v = 0; v < 3; ++v) EXPECT_EQ(pose.chosen[v].index, planted[v]);
    EXPECT_LT(pose.totalErrorPx, 1e-6);
    for (int j = 0; j < kJointCount; ++j) EXPECT_LT((pose.skeleton.joints[j] - truth.joints[j]).norm(), 1e-6);
    EXPECT_EQ(pose.tuplesTotal, 216u);
  }
}

TEST(PoseFusion, FlipAwareRecoversASwappedCandidate) {
  const Rig rig = circleRig(3);
  const Skeleton3D truth = standingPerson();
  std::vector<ViewCandidates> cands(3);
  for (int v = 0; v < 3; ++v) {
    PoseCandidate c;
    c.skeleton = projectSkeleton(rig.cameras[v], truth);
    if (v == 1) c.skeleton = c.skeleton.mirrored();  // the detector confused front and back
    cands[v].push_back(c);
  }
  const FusedPose plain = fuseMinimumReprojectionError(rig, cands, 0, false);
  const FusedPose flip = fuseMinimumReprojectionError(rig, cands, 0, true);
  // Mirroring the other two views instead fits as well (sides exchanged); the majority's
  // labelling is kept, so exactly the swapped view is mirrored.
  EXPECT_TRUE(flip.chosen[1].mirrored);
  EXPECT_FALSE(flip.chosen[0].mirrored);
  EXPECT_FALSE(flip.chosen[2].mirrored);
  EXPECT_LT(flip.totalErrorPx, 1e-6);
  EXPECT_GT(plain.totalErrorPx, 50.0);
  for (int j = 0; j < kJointCount; ++j) EXPECT_LT((flip.skeleton.joints[j] - truth.joints[j]).norm(), 1e-6);
  // Best detections with flips does the same with one candidate per view.
  const FusedPose best = fuseBestDetections(rig, cands, true);
  EXPECT_LT(best.totalErrorPx, 1e-6);
  EXPECT_TRUE(best.chosen[1].mirrored);
}

TEST(PoseFusion, TheMirroredFusionIsTheFusionOfTheMirroredViews) {
  const Rig rig = circleRig(3);
  const Skeleton3D truth = standingPerson();
  std::mt19937 rng(5);
  std::vector<ViewCandidates> cands(3), mirrored(3);
  for (int v = 0; v < 3; ++v) {
    PoseCandidate c;
    c.skeleton = jitter(projectSkeleton(rig.cameras[v], truth), 2.0, rng);
    cands[v].push_back(c);
    c.skeleton = c.skeleton.mirrored();
    mirrored[v].push_back(c);
  }
  const FusedPose fused = fuseMinimumReprojectionError(rig, cands, 0, false);
  const FusedPose expected = fuseMinimumReprojectionError(rig, mirrored, 0, false);
  const FusedPose m = mirroredFusedPose(fused);
  // Every view mirrored fits exactly as well: the same error, the same points with the sides
  // exchanged (the truth's right wrist is the mirrored fusion's left one).
  EXPECT_NEAR(m.totalErrorPx, fused.totalErrorPx, 1e-9);
  EXPECT_GT(fused.totalErrorPx, 1.0);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_LT((m.skeleton.joints[j] - expected.skeleton.joints[j]).norm(), 1e-9) << jointName(j);
    EXPECT_NEAR(m.jointErrorPx[j], expected.jointErrorPx[j], 1e-9) << jointName(j);
    for (int v = 0; v < 3; ++v) {
      EXPECT_LT((m.observed[v].joints[j] - expected.observed[v].joints[j]).norm(), 1e-12);
      EXPECT_LT((m.reprojected[v].joints[j] - expected.reprojected[v].joints[j]).norm(), 1e-9);
      EXPECT_NEAR(m.errorPx[v][j], expected.errorPx[v][j], 1e-9);
    }
  }
  const int rightWrist = static_cast<int>(Joint::RightWrist), leftWrist = static_cast<int>(Joint::LeftWrist);
  EXPECT_LT((m.skeleton.joints[leftWrist] - truth.joints[rightWrist]).norm(), 0.05);
  for (int v = 0; v < 3; ++v) EXPECT_TRUE(m.chosen[v].mirrored);
  // Twice is the fusion itself.
  const FusedPose back = mirroredFusedPose(m);
  for (int j = 0; j < kJointCount; ++j) EXPECT_EQ(back.skeleton.joints[j], fused.skeleton.joints[j]);
  for (int v = 0; v < 3; ++v) EXPECT_FALSE(back.chosen[v].mirrored);
}

TEST(PoseFusion, RobustDropsADominatingView) {
  const Rig rig = circleRig(4);
  const Skeleton3D truth = standingPerson();
  std::mt19937 rng(2);
  std::vector<ViewCandidates> cands(4);
  for (int v = 0; v < 4; ++v) {
    PoseCandidate c;
    c.skeleton = jitter(projectSkeleton(rig.cameras[v], truth), 1.0, rng);
    if (v == 2)
      for (auto& p : c.skeleton.joints) p += Eigen::Vector2d(70, -40);  // a wrong person in view 3
    cands[v].push_back(c);
  }
  FusionOptions o;
  o.method = FusionMethod::BestDetections;
  const FusedPose plain = fusePose(rig, cands, o);
  o.robust = true;
  const FusedPose robust = fusePose(rig, cands, o);
  EXPECT_TRUE(plain.viewUsed[2]);
  EXPECT_FALSE(robust.viewUsed[2]);
  EXPECT_EQ(robust.usedViewCount(), 3);
  double errPlain = 0, errRobust = 0;
  for (int j = 0; j < kJointCount; ++j) {
    errPlain += (plain.skeleton.joints[j] - truth.joints[j]).norm();
    errRobust += (robust.skeleton.joints[j] - truth.joints[j]).norm();
  }
  EXPECT_LT(errRobust, 0.3 * errPlain);
  // The dropped view is still measured against what it proposed.
  EXPECT_GT(robust.viewErrorPx[2], 14 * 40.0);
  // With clean views nothing is dropped.
  cands[2][0].skeleton = jitter(projectSkeleton(rig.cameras[2], truth), 1.0, rng);
  EXPECT_EQ(fusePose(rig, cands, o).usedViewCount(), 4);
}

TEST(PoseFusion, ViewsWithoutCandidatesAreLeftOut) {
  const Rig rig = circleRig(3);
  const Skeleton3D truth = standingPerson();
  std::vector<ViewCandidates> cands(3);
  for (int v : {0, 2}) cands[v].push_back({projectSkeleton(rig.cameras[v], truth), 1.0, {}, 0, {}});
  const FusedPose pose = fuseMinimumReprojectionError(rig, cands);
  EXPECT_EQ(pose.chosen[1].index, -1);
  EXPECT_FALSE(pose.viewUsed[1]);
  EXPECT_EQ(pose.usedViewCount(), 2);
  for (int j = 0; j < kJointCount; ++j) EXPECT_LT((pose.skeleton.joints[j] - truth.joints[j]).norm(), 1e-6);
  // The unused view still gets the reprojection.
  const Skeleton2D exact = projectSkeleton(rig.cameras[1], truth);
  for (int j = 0; j < kJointCount; ++j) EXPECT_LT((pose.reprojected[1].joints[j] - exact.joints[j]).norm(), 1e-4);
}

TEST(PoseFusion, WrongNumberOfViewsIsAnError) {
  const Rig rig = circleRig(3);
  std::vector<ViewCandidates> cands(2);
  EXPECT_THROW(fusePose(rig, cands), Error);
  EXPECT_THROW(fuseBestDetections(rig, cands), Error);
  EXPECT_THROW(fusionMethodFromName("median"), Error);
  EXPECT_EQ(fusionMethodFromName("centroid"), FusionMethod::ClusterCentroids);
}

}  // namespace
}  // namespace mvreid
