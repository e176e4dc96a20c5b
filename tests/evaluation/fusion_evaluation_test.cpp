// The built-in demo with the simulated detector: fusion and pose evaluation end to end.

#include "evaluation/fusion_evaluation.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "detection/simulated_detector.hpp"
#include "synthetic/synthetic_demo.hpp"

namespace mvreid {
namespace {

const DemoScene& demoScene() {
  static const DemoScene scene = [] {
    DemoOptions o;
    o.framesets = 4;
    return generateDemoScene(o);
  }();
  return scene;
}

FusionResults fuseDemo(const FrameSetFusionOptions& fusion, const SimulatedDetectorOptions& detector) {
  const DemoScene& scene = demoScene();
  FusionResults res;
  res.detector = kSimulatedDetectorName;
  res.options = fusion.fusion;
  res.cameras = scene.dataset.cameras;
  for (const auto& fs : scene.dataset.framesets) {
    std::vector<ViewCandidates> cands(res.cameras.size());
    for (std::size_t v = 0; v < res.cameras.size(); ++v)
      cands[v] = simulateViewCandidates(scene.annotations, fs.index, res.cameras[v], detector);
    FrameSetFusionRecord record;
    record.frameset = fs.index;
    const auto people = fuseFrameSet(scene.dataset.rig, cands, fusion);
    for (std::size_t p = 0; p < people.size(); ++p) record.people.push_back(makePersonRecord(static_cast<int>(p), people[p]));
    res.framesets.push_back(record);
  }
  res.complete = true;
  return res;
}

// The demo fused from its best detections, the candidates off by Gaussian noise of `sigma` px
// per axis alone (no left/right swaps, no outliers).
FusionResults bestOfGaussianNoise(double sigma) {
  SimulatedDetectorOptions det;
  det.noisePixels = sigma;
  det.swapProbability = 0.0;
  det.outlierProbability = 0.0;
  FrameSetFusionOptions fusion;
  fusion.fusion.method = FusionMethod::BestDetections;
  return fuseDemo(fusion, det);
}

TEST(FusionEvaluation, PoseEvaluationReproducesTheSimulatedNoise) {
  // Pure Gaussian noise of sigma px per axis: the distance of a candidate joint to the truth is
  // Rayleigh distributed with mean sigma * sqrt(pi / 2).
  const FusionEvaluation ev = evaluateFusionResults(demoScene().annotations, {bestOfGaussianNoise(3.0)});
  EXPECT_GT(ev.matchedPeople, 0);
  EXPECT_GE(ev.matchedPeople, ev.annotatedPeople * 3 / 4);
  const auto report = ev.evaluation.report(30.0);
  const SeriesSummary* single = report.find(kSingleCameraSeries);
  ASSERT_NE(single, nullptr);
  EXPECT_GT(single->poses, 20);
  const double expected = 3.0 * std::sqrt(M_PI / 2.0);
  EXPECT_NEAR(single->meanJointErrorPx, expected, 0.1 * expected);
  // Every joint of a 3 px detector is within 30 px.
  for (double rate : single->detectionRate)
    if (std::isfinite(rate)) {
      EXPECT_GT(rate, 0.99);
    }
}

TEST(FusionEvaluation, MreBeatsSingleCameraBestDetection) {
  SimulatedDetectorOptions det;  // the detector's defaults: noise, swaps and outliers
  FrameSetFusionOptions fusion;
  fusion.fusion.method = FusionMethod::MinimumReprojectionError;
  fusion.fusion.flipAware = true;
  const FusionResults mre = fuseDemo(fusion, det);
  fusion.fusion.method = FusionMethod::ClusterCentroids;
  const FusionResults centroid = fuseDemo(fusion, det);
  const FusionEvaluation ev = evaluateFusionResults(demoScene().annotations, {mre, centroid});
  const auto report = ev.evaluation.report(30.0);
  const SeriesSummary* single = report.find(kSingleCameraSeries);
  const SeriesSummary* m = report.find("mre+flip");
  ASSERT_NE(single, nullptr);
  ASSERT_NE(m, nullptr);
  ASSERT_NE(report.find("centroid"), nullptr);
  EXPECT_LT(m->meanJointErrorPx, single->meanJointErrorPx);
  EXPECT_LT(m->meanTotalErrorPx, single->meanTotalErrorPx);
  // MRE's reprojection error series is there for the pictures it fused.
  int withReprojection = 0;
  for (double e : report.reprojectionErrorPx) withReprojection += std::isfinite(e);
  EXPECT_GT(withReprojection, 0);
}

TEST(FusionEvaluation, MirroredPeopleAreMatchedAndCountedAsTheirOwnFigure) {
  // The same fusion twice, the second with every other person's left and right exchanged: a
  // mirrored skeleton reprojects as well as the right one, joint for joint it is a body's width
  // off. Both are matched to the same people; the mirrored ones are counted, and as if unmirrored
  // their error is the right fusion's.
  const FusionResults right = bestOfGaussianNoise(2.0);
  FusionResults mirrored = right;
  int swapped = 0;
  for (auto& f : mirrored.framesets)
    for (std::size_t p = 0; p < f.people.size(); p += 2) {
      f.people[p].pose = mirroredFusedPose(f.people[p].pose);
      ++swapped;
    }
  const FusionEvaluation a = evaluateFusionResults(demoScene().annotations, {right});
  const FusionEvaluation b = evaluateFusionResults(demoScene().annotations, {mirrored});
  ASSERT_EQ(a.people.size(), 1u);
  ASSERT_EQ(b.people.size(), 1u);
  EXPECT_GT(a.matchedPeople, 0);
  EXPECT_EQ(b.matchedPeople, a.matchedPeople);
  EXPECT_EQ(a.people[0].mirrored, 0);
  EXPECT_TRUE(std::isnan(a.people[0].mirroredErrorPx));
  EXPECT_EQ(b.people[0].mirrored, swapped);
  ASSERT_EQ(b.people[0].people.size(), a.people[0].people.size());
  // As if unmirrored, the mirrored people's pictures have the right fusion's error.
  const auto ra = a.evaluation.report(), rb = b.evaluation.report();
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.people[0].people.size(); ++i) {
    const MatchedPersonEvaluation& pa = a.people[0].people[i];
    const MatchedPersonEvaluation& pb = b.people[0].people[i];
    EXPECT_EQ(pa.person, pb.person);
    EXPECT_EQ(pb.mirrored, pb.fused % 2 == 0);
    EXPECT_NEAR(pb.distancePx, pa.distancePx, 1e-9);  // left/right-free: the same
    if (!pb.mirrored) continue;
    EXPECT_NEAR(pb.mirroredPx, pa.asFusedPx, 1e-9);
    for (std::size_t k = 0; k < ra.pictures.size(); ++k)
      if (ra.pictures[k].frameset == pa.frameset && ra.pictures[k].person == pa.person) {
        sum += ra.perPictureErrorPx.at(fusionSeriesName(right))[k];
        ++n;
      }
  }
  ASSERT_GT(n, 0);
  EXPECT_NEAR(b.people[0].unmirroredErrorPx, sum / n, 1e-6);
  EXPECT_GT(b.people[0].mirroredErrorPx, 3 * b.people[0].unmirroredErrorPx);
}

// The 3D joint error against the annotations triangulated with the rig: without noise the fused
// skeletons are the scene's own, so as fused they lie on the triangulated annotations and a
// skeleton mirrored as a whole lies, joint for joint, as far off as the scene's 3D truth puts
// each joint from its mirrored one; left and right in their nearer pairing, on them again.
TEST(FusionEvaluation, JointErrorIn3DAgainstTheTriangulatedAnnotations) {
  const FusionResults right = bestOfGaussianNoise(0.0);
  FusionResults mirrored = right;
  for (auto& f : mirrored.framesets)
    for (auto& p : f.people) p.pose = mirroredFusedPose(p.pose);
  const Rig& rig = demoScene().dataset.rig;
  const FusionEvaluation a = evaluateFusionResults(demoScene().annotations, {right}, {}, &rig);
  const FusionEvaluation b = evaluateFusionResults(demoScene().annotations, {mirrored}, {}, &rig);
  ASSERT_EQ(b.people.size(), 1u);
  EXPECT_LT(a.people[0].jointErrorM, 1e-6);
  EXPECT_LT(b.people[0].sideFreeJointErrorM, 1e-6);
  ASSERT_FALSE(b.people[0].people.empty());
  double sum = 0.0;
  int joints = 0;
  for (const MatchedPersonEvaluation& m : b.people[0].people) {
    const PersonPose3D* truth = demoScene().truth.find(m.frameset, m.person);
    ASSERT_NE(truth, nullptr);
    const auto f = std::find_if(mirrored.framesets.begin(), mirrored.framesets.end(),
                                [&](const FrameSetFusionRecord& r) { return r.frameset == m.frameset; });
    ASSERT_NE(f, mirrored.framesets.end());
    const Skeleton3D& fused = f->people[static_cast<std::size_t>(m.fused)].pose.skeleton;
    double personSum = 0.0;
    int personJoints = 0;
    for (int j = 0; j < kJointCount; ++j) {
      const auto i = static_cast<std::size_t>(j), k = static_cast<std::size_t>(mirroredJoint(j));
      if (!fused.valid[i] || !truth->skeleton.valid[i] || !truth->skeleton.valid[k]) continue;
      personSum += (truth->skeleton.joints[k] - truth->skeleton.joints[i]).norm();
      ++personJoints;
    }
    EXPECT_EQ(m.joints3d, personJoints) << m.person;
    EXPECT_NEAR(m.jointErrorM, personSum / personJoints, 1e-6) << m.person;
    EXPECT_GT(m.jointErrorM, 0.1) << m.person;
    sum += personSum;
    joints += personJoints;
  }
  EXPECT_NEAR(b.people[0].jointErrorM, sum / joints, 1e-6);
  // Without a rig: no 3D error.
  EXPECT_TRUE(std::isnan(evaluateFusionResults(demoScene().annotations, {right}).people[0].jointErrorM));
}

}  // namespace
}  // namespace mvreid
