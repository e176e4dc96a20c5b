// Acceptance on real data, through the command line as a user runs it: the Pose2Sim
// single-person recording (4 portrait HD videos, 100 frames) with the OpenPose BODY_25B
// detections its authors shipped, imported, fused (MRE, flip-aware, robust joints) and exported
// to OpenSim's TRC. Every frame-set has exactly one person (the balancing man; the bystander in
// two of the four views is no person), of an adult's stature (the head 1.4-2.1 m above the
// floor: Qualisys' world has z up and z = 0 on the floor, where its L-frame lay), and the fused
// skeleton reprojects onto the detections' confident joints as closely as Pose2Sim's own
// triangulation does (median about 10.7 px).
// The same run followed over time (fuse --track, Butterworth filter, bone-length prior) shares
// the import, which is most of the test's time: one person, one track over the 100 frames; a
// person's bones do not change length, so their coefficient of variation over the track measures
// the noise left, and the goal is Pose2Sim's own triangulation of the same detections (per limb
// bone, right/left: upper arm 5.1/6.7 %, forearm 10.1/7.0 %, thigh 3.8/4.9 %, shank 7.1/9.0 %).
// Smoothing must not buy that by leaving the detections: the tracked skeletons' median
// reprojection error stays under Pose2Sim's 10.7 px.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include "dataset/dataset.hpp"
#include "detection/detection_source.hpp"
#include "detection/detection_source_io.hpp"
#include "fusion/fusion_result_io.hpp"
#include "skeleton/skeleton.hpp"
#include "support/test_support.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Coefficient of variation (sample standard deviation / mean), computed here from the
// skeletons in the file rather than taken from the tracker's own summary.
double variation(const std::vector<double>& v) {
  double mean = 0;
  for (double x : v) mean += x;
  mean /= v.size();
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / (v.size() - 1)) / mean;
}

// fuse --track on the imported dataset `d`: one track whose limb bones vary less than
// Pose2Sim's triangulation's while the skeletons stay on their detections.
void expectOneSteadyTrack(const std::string& d, const fs::path& f) {
  auto r = test::runCli({"fuse", "--dataset", d, "--detector", "imported", "--method", "mre", "--flip",
                         "--robust-joints", "--track", "--filter", "butterworth", "--bone-prior", "--output",
                         f.string(), "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json summary = Json::parse(r.out);
  ASSERT_EQ(summary["tracking"]["tracks"], 1);

  const FusionResults results = loadFusionResults(f);
  ASSERT_EQ(results.framesets.size(), 100u);
  ASSERT_EQ(results.tracks.size(), 1u);
  EXPECT_EQ(results.tracks[0].framesets, 100);
  EXPECT_EQ(results.tracks[0].filled, 0);
  EXPECT_EQ(results.tracking["filter"], "butterworth");
  EXPECT_EQ(results.tracking["bone_prior"], true);

  std::map<std::string, std::vector<double>> lengths;
  std::vector<double> errors;
  for (const auto& fs : results.framesets) {
    ASSERT_EQ(fs.people.size(), 1u) << "frame-set " << fs.frameset;
    const FusedPersonRecord& p = fs.people[0];
    EXPECT_EQ(p.track, 0) << "frame-set " << fs.frameset;
    EXPECT_FALSE(p.filled);
    const Skeleton3D& s = p.pose.skeleton;
    for (std::size_t b = 0; b < skeletonBones().size(); ++b) {
      const auto [a, c] = skeletonBones()[b];
      if (s.valid[a] && s.valid[c]) lengths[boneName(static_cast<int>(b))].push_back((s.joints[a] - s.joints[c]).norm());
    }
    // Against every confident joint the detections gave (confidence >= 0.3), as Pose2Sim measures.
    for (std::size_t v = 0; v < p.pose.viewCount(); ++v)
      for (int j = 0; j < kJointCount; ++j)
        if (p.pose.observed[v].valid[j] && std::isfinite(p.pose.errorPx[v][j])) errors.push_back(p.pose.errorPx[v][j]);
  }
  const std::map<std::string, double> pose2sim = {
      {"right_shoulder-right_elbow", 0.051}, {"left_shoulder-left_elbow", 0.067}, {"right_elbow-right_wrist", 0.101},
      {"left_elbow-left_wrist", 0.070},      {"right_hip-right_knee", 0.038},     {"left_hip-left_knee", 0.049},
      {"right_knee-right_ankle", 0.071},     {"left_knee-left_ankle", 0.090}};
  const Json& cvFused = summary["tracking"]["per_track"][0]["limb_bone_cv_fused"];
  for (const auto& [bone, goal] : pose2sim) {
    ASSERT_GE(lengths[bone].size(), 90u) << bone;
    const double cv = variation(lengths[bone]);
    std::printf("%-28s CV %.1f %% fused, %.1f %% tracked (Pose2Sim %.1f %%), median %.3f m\n", bone.c_str(),
                100 * cvFused[bone].get<double>(), 100 * cv, 100 * goal, median(lengths[bone]));
    EXPECT_LT(cv, goal) << bone;
    EXPECT_NEAR(cv, results.tracks[0].boneCvTracked[*boneFromName(bone)], 1e-9) << bone;
  }
  const double tracked = median(errors);
  std::printf("tracked: median reprojection error %.2f px fused, %.2f px tracked over %zu observations\n",
              results.tracks[0].reprojectionFusedPx, tracked, errors.size());
  EXPECT_LT(tracked, 10.7);
  EXPECT_LT(tracked, 1.3 * results.tracks[0].reprojectionFusedPx);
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

  expectOneSteadyTrack(d, tmp / "tracked.json");
}

}  // namespace
}  // namespace mvreid
