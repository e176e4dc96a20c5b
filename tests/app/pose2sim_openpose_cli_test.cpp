// Acceptance on real data, through the command line as a user runs it: the Pose2Sim
// single-person recording (4 portrait HD videos, 100 frames) with the OpenPose BODY_25B
// detections its authors shipped, imported, fused (MRE, flip-aware, robust joints) and exported
// to OpenSim's TRC. Every frame-set has exactly one person (the balancing man; the bystander in
// two of the four views is no person), of an adult's stature (the head 1.4-2.1 m above the
// floor: Qualisys' world has z up and z = 0 on the floor, where its L-frame lay), and the fused
// skeleton reprojects onto the detections' confident joints as closely as Pose2Sim's own
// triangulation does (median about 10.7 px).

#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "dataset/dataset.hpp"
#include "dataset/detection_source.hpp"
#include "dataset/detection_source_io.hpp"
#include "fusion/fusion_result_io.hpp"
#include "support/test_support.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

TEST(Pose2SimOpenPose, EveryFrameOnePersonReprojectingLikePose2Sim) {
  MVREID_SHARED_FILE(first, "data/pose2sim-demo/single-person/pose/cam01_json/cam01.0000.json");
  const fs::path recording = first.parent_path().parent_path().parent_path();
  test::TempDir tmp;
  const std::string d = (tmp / "D").string(), f = (tmp / "F.json").string();

  auto r = test::runCli({"import", "pose2sim", recording.string(), "--every", "1", "--output", d, "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = test::runCli({"import", "detections", "--dataset", d, "--format", "openpose", "--layout", "body_25b",
                    (recording / "pose").string(), "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json imported = Json::parse(r.out);
  EXPECT_EQ(imported["source"], "openpose-body_25b");
  EXPECT_EQ(imported["framesets"], 100);
  EXPECT_EQ(imported["matched"], 400);
  EXPECT_EQ(imported["unmatched"], 0);
  // Importing again replaces the source, it does not add a second one.
  r = test::runCli({"import", "detections", "--dataset", d, "--format", "openpose", "--layout", "body_25b",
                    (recording / "pose").string(), "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Dataset dataset = loadDataset(d);
  EXPECT_EQ(detectionSourceNames(dataset), std::vector<std::string>{"openpose-body_25b"});

  r = test::runCli({"fuse", "--dataset", d, "--detector", "imported", "--method", "mre", "--flip", "--robust-joints",
                    "--output", f, "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const FusionResults results = loadFusionResults(f);
  EXPECT_EQ(results.detector, "imported:openpose-body_25b");
  ASSERT_EQ(results.framesets.size(), 100u);

  std::vector<double> errors, usedErrors, statures;
  for (const auto& fs : results.framesets) {
    ASSERT_EQ(fs.people.size(), 1u) << "frame-set " << fs.frameset;
    const FusedPose& pose = fs.people[0].pose;
    ASSERT_TRUE(pose.skeleton.valid[0]) << "frame-set " << fs.frameset;
    const double stature = pose.skeleton.joints[0].z();
    statures.push_back(stature);
    EXPECT_GT(stature, 1.4) << "frame-set " << fs.frameset;
    EXPECT_LT(stature, 2.1) << "frame-set " << fs.frameset;
    // The observations are the chosen detections' joints with confidence >= 0.3: every one of
    // them is measured, those the robust step left out of triangulation included.
    for (std::size_t v = 0; v < pose.viewCount(); ++v)
      for (int j = 0; j < kJointCount; ++j) {
        if (!pose.observed[v].valid[j]) continue;
        EXPECT_GE(pose.observed[v].confidence[j], 0.3);
        const double e = pose.errorPx[v][j];
        if (!std::isfinite(e)) continue;
        errors.push_back(e);
        if (pose.viewUsed[v]) usedErrors.push_back(e);
      }
  }
  const double all = median(errors), used = median(usedErrors);
  std::printf("median reprojection error against the confident joints: %.2f px over %zu observations "
              "(%.2f px over the views used); stature median %.2f m\n",
              all, errors.size(), used, median(statures));
  EXPECT_GT(errors.size(), 100u * 3 * 10);
  EXPECT_LE(all, 10.7);  // Pose2Sim's own triangulation of these detections

  // OpenSim's TRC of the run: 100 rows at the videos' 60 frames per second.
  const std::string trc = (tmp / "walk.trc").string();
  r = test::runCli({"export", "--results", f, "--format", "trc", "--output", trc});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string text = readFileBytes(trc);
  EXPECT_NE(text.find("\n60.0000\t60.0000\t100\t14\tm\t"), std::string::npos);
}

}  // namespace
}  // namespace mvreid
