// Refining and finding real calibrations from the people in the scene:
//   * Pose2Sim single-person: Qualisys' board calibration, the recording's own OpenPose BODY_25B
//     keypoints (the Pose2Sim authors'), fused by the project's chain;
//   * Panoptic demo: the dome's calibration, the parts detector (PARSE model).
// Each calibration is perturbed here (every camera turned by 2 degrees and moved by 5 cm, focal
// lengths by 3 % where said) and refined; the result is compared with the original calibration
// after the gauge (Eigen's own Umeyama fit of the camera centres). What the people define is the
// rig that fits their joints best, which is not exactly the board's: the refinement from the
// original calibration finds it too, and the perturbation must be gone from the result (it
// lands where the unperturbed start does); how far that rig is from the board's is bounded by
// what was measured (docs/accuracy.md).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "calibration/calibration_io.hpp"
#include "calibration_refinement/rig_from_people.hpp"
#include "calibration_refinement/rig_refinement.hpp"
#include "detection/detection_import.hpp"
#include "detection/detection_source_io.hpp"
#include "dataset/importers.hpp"
#include "pipeline/fusion_run.hpp"
#include "calibration_refinement/refinement_fixture.hpp"
#include "support/test_support.hpp"

namespace mvreid {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

using Distance = test::RigDistance;
Distance afterGauge(const Rig& rig, const Rig& truth) { return test::rigDistance(rig, truth); }

RigPerturbation perturbation(double focal) {
  RigPerturbation p;
  p.rotationDegrees = 2;
  p.translationMetres = 0.05;
  p.focalFraction = focal;
  p.seed = 1;
  return p;
}

void print(const char* what, const RigRefinement& r, const Rig& original);

struct TwoStarts {
  RigRefinement fromOriginal, fromPerturbed;
};

// The refinement (dataset's world) from the original calibration and from it perturbed by 2
// degrees, 5 cm and `focal`; the perturbation must be gone from the second (the same rig as the
// first).
TwoStarts refineFromBoth(const Rig& original, const std::vector<JointTrack>& tracks, RefinedParameters refine,
                         double focal) {
  RigRefinementOptions o;
  o.world = RefinementWorld::Dataset;
  o.maxIterations = 500;
  o.refine = refine;
  TwoStarts r{refineRig(original, tracks, o), refineRig(perturbRig(original, perturbation(focal)), tracks, o)};
  const std::string what = refinedParametersName(refine);
  print((what + " from the original").c_str(), r.fromOriginal, original);
  print((what + (focal > 0 ? " from 2 deg, 5 cm, 3 % off" : " from 2 deg, 5 cm off")).c_str(), r.fromPerturbed, original);
  EXPECT_EQ(r.fromPerturbed.solve.status, BundleStatus::Converged);
  const Distance same = afterGauge(r.fromPerturbed.rig, r.fromOriginal.rig);
  EXPECT_LT(same.centre, 0.001) << what;
  EXPECT_LT(same.rotation, 0.01 * kDeg) << what;
  return r;
}

void print(const char* what, const RigRefinement& r, const Rig& original) {
  const Distance d = afterGauge(r.rig, original);
  std::printf("%-38s median %.2f -> %.2f px, p90 %.2f -> %.2f px, %d iterations; from the original after the gauge: "
              "%.2f cm, %.3f deg\n",
              what, r.before.medianPx, r.after.medianPx, r.before.p90Px, r.after.p90Px, r.solve.iterations,
              100 * d.centre, d.rotation / kDeg);
}

TEST(RefinementRealData, Pose2SimOpenPoseRefinedAndFound) {
  MVREID_SHARED_FILE(calibration, "data/pose2sim-demo/single-person/calibration/Calib.qca.txt");
  MVREID_SHARED_FILE(first, "data/pose2sim-demo/single-person/pose/cam01_json/cam01.0000.json");
  // The recording without its videos: cameras, 100 frame-sets at 60 fps named by frame number,
  // and the OpenPose detections matched to them (nothing here reads an image).
  test::TempDir dir;
  Dataset d;
  d.folder = dir.path();
  d.name = "pose2sim";
  d.rig = readRig(calibration);
  d.cameras = d.rig.ids();
  const int every = test::leanRealDataTests() ? 4 : 1;  // the sanitizer build: 25 frame-sets
  for (int i = 0; i < 100; i += every) {
    FrameSet fs{i, i / 60.0, {}};
    for (const auto& c : d.cameras) fs.images[c] = "images/" + c + "/" + std::to_string(i) + ".jpg";
    d.framesets.push_back(fs);
  }
  DetectionImportOptions di;
  di.layout = KeypointLayout::Body25B;
  di.input = first.parent_path().parent_path();
  const DetectionSource source = importDetections(d, di);
  saveDetectionSource(source, detectionSourcePath(d, source.name));
  FusionRunOptions run;
  run.detector = FusionDetector::Imported;
  run.fusion.flipAware = true;
  run.fusion.robustJoints = true;
  const FusionRun fused = fuseDataset(d, run);
  const std::vector<JointTrack> tracks = jointTracksFromResults(fused.results, d.rig);
  ASSERT_GE(tracks.size(), test::leanRealDataTests() ? 150u : 700u);

  const TwoStarts extrinsics = refineFromBoth(d.rig, tracks, RefinedParameters::Extrinsics, 0.0);
  // That rig reprojects the keypoints better than the board's calibration, and lies within 3 cm
  // and 1.1 degrees of it (measured: 2.2 cm, 0.96 degrees: the people and the board disagree).
  EXPECT_LT(extrinsics.fromPerturbed.after.medianPx, extrinsics.fromOriginal.before.medianPx);
  const Distance off = afterGauge(extrinsics.fromPerturbed.rig, d.rig);
  EXPECT_LT(off.centre, test::leanRealDataTests() ? 0.035 : 0.03);  // every 4th frame-set when lean: 3.03 cm
  EXPECT_LT(off.rotation, 1.1 * kDeg);
  const RigRefinement& fromOriginal = extrinsics.fromOriginal;

  // Focal lengths 3 % off as well: one person on a treadmill cannot tell focal length from
  // distance (the focal lengths go 8-10 % off), but the same rig is found from either start.
  const TwoStarts focal = refineFromBoth(d.rig, tracks, RefinedParameters::Focal, 0.03);
  for (std::size_t c = 0; c < d.rig.cameras.size(); ++c)
    EXPECT_NEAR(focal.fromPerturbed.rig.cameras[c].K(0, 0) / focal.fromOriginal.rig.cameras[c].K(0, 0), 1.0, 1e-4);

  // Found from the intrinsics alone: the same rig again (the scale set by a height, taken out by
  // the gauge).
  RigFromPeopleOptions fo;
  fo.scale.personHeight = 1.6;
  fo.refinement.maxIterations = 500;
  const RigFromPeople found = rigFromPeople(d.rig, tracks, fo);
  print("found from the intrinsics", found.refinement, d.rig);
  const Distance sameFound = afterGauge(found.rig, fromOriginal.rig);
  EXPECT_LT(sameFound.centre, 0.001);
  EXPECT_LT(sameFound.rotation, 0.01 * kDeg);
  int tree = 0;
  for (const CameraPairReport& p : found.pairs) tree += p.tree;
  EXPECT_EQ(tree, 3);
}

TEST(RefinementRealData, PanopticPartsDetectorRefinedWithWarnings) {
  MVREID_SHARED_FILE(parameters, "data/panoptic-demo/camera_parameters.json");
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  test::TempDir dir;
  PanopticImportOptions io;
  io.source = parameters.parent_path();
  io.cameras = {"00_03", "00_06", "00_12", "00_13", "00_23"};
  const Dataset d = importPanoptic(io, dir / "pan");
  FusionRunOptions run;
  run.detector = FusionDetector::Pbd;
  run.model = model;
  run.pbd.targetWidth = 426;
  run.pbd.targetHeight = 240;
  run.pbd.threshold = -1.0;
  run.pbd.nms = true;
  run.pbd.nmsOverlap = 0.1;
  run.pbd.topK = 10;
  run.fusion.flipAware = true;
  run.fusion.robustJoints = true;
  run.floorPass = true;
  run.up = Eigen::Vector3d(0, -1, 0);
  // The sanitizer build detects in three of the five frame-sets.
  if (test::leanRealDataTests()) run.framesets = {0, 2, 4};
  const FusionRun fused = fuseDataset(d, run);
  const std::vector<JointTrack> tracks = jointTracksFromResults(fused.results, d.rig);

  const RigRefinement fromPerturbed = refineFromBoth(d.rig, tracks, RefinedParameters::Extrinsics, 0.0).fromPerturbed;
  // A few hundred observations of a detector 10-20 px off: every camera but the world's anchor is
  // named barely constrained (under 100 observations each), so nobody takes this rig for the
  // dome's (the median error may even grow: the solve weighs the large errors too).
  int warned = 0;
  for (const RefinementWarning& w : fromPerturbed.warnings) warned += w.code == "barely-constrained";
  EXPECT_GE(warned, 4);
}

}  // namespace
}  // namespace mvreid
