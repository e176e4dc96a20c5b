// mvreid demo through the command line: writes a loadable, labelled dataset; deterministic per
// seed; larger rigs and crowds fused and evaluated end to end against their ground truth.

#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "support/test_support.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

TEST(DemoCli, WritesTheSyntheticDemo) {
  test::TempDir tmp;
  const auto r = test::runCli({"demo", "--output", (tmp / "demo").string(), "--seed", "3", "--framesets", "4", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json summary = Json::parse(r.out);
  EXPECT_EQ(summary["synthetic"], "synthetic demo");
  EXPECT_EQ(summary["framesets"], 4);
  const Dataset d = loadDataset(tmp / "demo");
  EXPECT_EQ(d.synthetic, "synthetic demo");
  EXPECT_EQ(d.cameras.size(), 3u);
  EXPECT_EQ(d.persons.size(), 4u);
  EXPECT_TRUE(fs::exists(tmp / "demo" / "ground_truth.json"));
  EXPECT_FALSE(loadAnnotations(tmp / "demo" / "annotations.json").items.empty());

  // Same seed, same bytes.
  const auto again = test::runCli({"demo", "-o", (tmp / "again").string(), "--seed", "3", "--framesets", "4", "-q"});
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(readFileBytes(tmp / "demo" / "annotations.json"), readFileBytes(tmp / "again" / "annotations.json"));
  EXPECT_EQ(readFileBytes(tmp / "demo" / "images/cam2/0003.jpg"), readFileBytes(tmp / "again" / "images/cam2/0003.jpg"));
}

TEST(DemoCli, RefusesToReplaceOtherFolders) {
  test::TempDir tmp;
  fs::create_directories(tmp / "work");
  writeFileAtomic(tmp / "work" / "thesis.txt", "precious");
  const auto r = test::runCli({"demo", "--output", (tmp / "work").string(), "-q", "--framesets", "1"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("not a dataset folder"), std::string::npos) << r.err;
  EXPECT_EQ(readFileBytes(tmp / "work" / "thesis.txt"), "precious");
  const auto missing = test::runCli({"demo"});
  EXPECT_NE(missing.exitCode, 0);
}

TEST(DemoCli, LargerRigsAndCrowdsOfTheRequestedSize) {
  test::TempDir tmp;
  const auto r = test::runCli({"demo", "-o", (tmp / "demo").string(), "--cameras", "8", "--people", "6", "--framesets",
                               "2", "--size", "320x240", "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Dataset d = loadDataset(tmp / "demo");  // checks every image against its calibrated size
  EXPECT_EQ(d.synthetic, "synthetic demo");
  EXPECT_EQ(d.cameras.size(), 8u);
  EXPECT_EQ(d.persons.size(), 6u);
  EXPECT_EQ(d.framesets.size(), 2u);
  EXPECT_EQ(d.rig.cameras[7].width, 320);
  EXPECT_EQ(readImageSize(d.imagePath(d.framesets[1], "cam8")), cv::Size(320, 240));
  EXPECT_EQ(d.source, "synthetic demo: seed 1, cameras 8, people 6, size 320x240");
  EXPECT_EQ(Json::parse(r.out)["name"], "mvreid synthetic demo (seed 1, 8 cameras, 6 people)");

  for (const auto& [option, value] : std::vector<std::pair<std::string, std::string>>{
           {"--cameras", "0"}, {"--cameras", "33"}, {"--people", "17"}, {"--size", "32x20"}, {"--size", "wide"}}) {
    const auto bad = test::runCli({"demo", "-o", (tmp / "bad").string(), option, value, "-q"});
    EXPECT_NE(bad.exitCode, 0) << option << " " << value;
    EXPECT_NE(bad.err.find(option), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(tmp / "bad"));
  }
}

// demo -> fuse (simulated detector, MRE) -> eval-pose: every person of every frame-set is found
// and the fused skeletons reproject onto the ground truth better than any single view's best
// detection.
void fuseAndEvaluate(int cameras, int people, int framesets, int k) {
  test::TempDir tmp;
  const std::string demo = (tmp / "demo").string(), fused = (tmp / "mre.json").string();
  auto r = test::runCli({"demo", "-o", demo, "--cameras", std::to_string(cameras), "--people", std::to_string(people),
                         "--framesets", std::to_string(framesets), "--size", "320x240", "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = test::runCli({"fuse", "-d", demo, "--method", "mre", "--k", std::to_string(k), "-o", fused, "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json results = readJsonFile(fused);
  ASSERT_EQ(results["framesets"].size(), static_cast<std::size_t>(framesets));
  for (const Json& f : results["framesets"]) EXPECT_EQ(f["people"].size(), static_cast<std::size_t>(people));
  r = test::runCli({"eval-pose", "-d", demo, "--results", fused, "--json", (tmp / "eval.json").string(), "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json eval = readJsonFile(tmp / "eval.json");
  EXPECT_EQ(eval["annotated_people"], people * framesets);
  EXPECT_EQ(eval["matched_people"], people * framesets);
  double mre = 0, single = 0;
  for (const Json& series : eval["series"]) {
    (series["name"] == "mre" ? mre : single) = series["mean_joint_error_px"].get<double>();
    if (series["name"] != "mre") continue;
    for (const auto& [group, rate] : series["groups"].items()) {
      EXPECT_GT(rate["detection_rate"].get<double>(), 0.95) << group;
    }
  }
  EXPECT_GT(mre, 0.0);
  EXPECT_LT(mre, 6.0);  // the simulated detector's 4 px noise, swaps and outliers, fused
  EXPECT_LT(mre, 0.7 * single);
}

TEST(DemoCli, EightCamerasSixPeopleFusedAndEvaluated) { fuseAndEvaluate(8, 6, 2, 3); }
TEST(DemoCli, SixteenCamerasTenPeopleFusedAndEvaluated) { fuseAndEvaluate(16, 10, 1, 1); }

}  // namespace
}  // namespace mvreid
