// The built-in demo with the simulated detector: fusion and pose evaluation end to end.

#include "evaluation/fusion_evaluation.hpp"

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

TEST(FusionEvaluation, PoseEvaluationReproducesTheSimulatedNoise) {
  // Pure Gaussian noise of sigma px per axis: the distance of a candidate joint to the truth is
  // Rayleigh distributed with mean sigma * sqrt(pi / 2).
  SimulatedDetectorOptions det;
  det.noisePixels = 3.0;
  det.swapProbability = 0.0;
  det.outlierProbability = 0.0;
  FrameSetFusionOptions fusion;
  fusion.fusion.method = FusionMethod::BestDetections;
  const FusionEvaluation ev = evaluateFusionResults(demoScene().annotations, {fuseDemo(fusion, det)});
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

}  // namespace
}  // namespace mvreid
