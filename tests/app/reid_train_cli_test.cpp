// mvreid reid-train and reid-crops --metric on small crop folders made here: a metric is learned,
// written, used, and refused when it cannot serve; training refuses sets it cannot learn from.

#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "support/test_support.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

// `identities` people of their own colours (a top and trousers), `images` crops each, alternating
// between two cameras, with noise.
void writeCrops(const fs::path& dir, int identities, int images) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> u(0, 255);
  for (int p = 0; p < identities; ++p) {
    const cv::Scalar top(u(rng), u(rng), u(rng)), bottom(u(rng), u(rng), u(rng));
    fs::create_directories(dir / ("p" + std::to_string(p)));
    for (int k = 0; k < images; ++k) {
      cv::Mat crop(128, 48, CV_8UC3, cv::Scalar(120, 120, 120));
      cv::rectangle(crop, cv::Rect(10, 15, 28, 50), top, cv::FILLED);
      cv::rectangle(crop, cv::Rect(12, 65, 24, 55), bottom, cv::FILLED);
      cv::Mat noise(crop.size(), CV_8UC3);
      cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(12));
      crop += noise;
      const std::string name = "0" + std::to_string(1 + k % 2) + "_" + std::to_string(1 + k) + ".png";
      ASSERT_TRUE(cv::imwrite((dir / ("p" + std::to_string(p)) / name).string(), crop));
    }
  }
}

TEST(ReidTrainCli, LearnsWritesAndRanksWithAMetric) {
  test::TempDir tmp;
  writeCrops(tmp / "crops", 6, 4);
  const std::string crops = (tmp / "crops").string(), metric = (tmp / "m.json").string();
  auto r = test::runCli({"reid-train", "--crops", crops, "--metric", "kissme", "--dimension", "20", "--output", metric});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json report = Json::parse(r.out);
  EXPECT_EQ(report["images"], 24);
  EXPECT_EQ(report["identities"], 6);
  EXPECT_EQ(report["metric"], "kissme");
  EXPECT_NE(r.err.find("describing crops 24/24"), std::string::npos) << r.err;  // progress
  const Json file = readJsonFile(metric);
  EXPECT_EQ(file["format"], "mvreid-metric");
  EXPECT_EQ(file["version"], 1);
  EXPECT_EQ(file["descriptor"]["name"], "stripe");
  EXPECT_EQ(file["training"]["images"], 24);
  EXPECT_EQ(file["training"]["set"], crops);

  r = test::runCli({"reid-crops", "--query", crops, "--gallery", crops, "--metric", metric});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json ranked = Json::parse(r.out);
  EXPECT_EQ(ranked["metric"]["kind"], "kissme");
  EXPECT_EQ(ranked["queries"], 24);
  EXPECT_EQ(ranked["rank1"], 1.0);  // six people of distinct colours

  // Several candidates are tuned on held-out identities and reported.
  r = test::runCli({"reid-train", "--crops", crops, "--metric", "xqda", "--regularisation", "0.001,0.1",
                    "--tune-fraction", "0.34", "--output", metric, "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(Json::parse(r.out)["tuning"].size(), 2u);
  EXPECT_EQ(Json::parse(r.out)["tuning_identities"].size(), 2u);
}

TEST(ReidTrainCli, RefusesSetsWithoutPairsToLearnFrom) {
  test::TempDir tmp;
  writeCrops(tmp / "one", 1, 4);
  writeCrops(tmp / "single", 5, 1);
  auto r = test::runCli({"reid-train", "--crops", (tmp / "one").string(), "--output", (tmp / "m.json").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("identities: training needs at least two identities (got 1)"), std::string::npos) << r.err;
  r = test::runCli({"reid-train", "--crops", (tmp / "single").string(), "--output", (tmp / "m.json").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("identities: every identity has one example"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "m.json"));
  r = test::runCli({"reid-train", "--crops", (tmp / "one").string(), "--metric", "lmnn", "--output", (tmp / "m.json").string()});
  EXPECT_NE(r.err.find("--metric: expected xqda or kissme"), std::string::npos) << r.err;
}

TEST(ReidTrainCli, AMetricOfAnotherDescriptorOrVersionIsRefusedNamingTheField) {
  test::TempDir tmp;
  writeCrops(tmp / "crops", 4, 4);
  const std::string crops = (tmp / "crops").string(), metric = (tmp / "m.json").string();
  ASSERT_EQ(test::runCli({"reid-train", "--crops", crops, "--metric", "kissme", "--output", metric, "-q"}).exitCode, 0);
  auto rank = [&](const std::vector<std::string>& extra, const std::string& file) {
    std::vector<std::string> args = {"reid-crops", "--query", crops, "--gallery", crops, "--metric", file};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::runCli(args);
  };
  auto r = rank({"--hsv-bins", "4"}, metric);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(metric + ": descriptor.parameters.hsv_bins: the metric was trained on 8, this run describes with 4"),
            std::string::npos)
      << r.err;
  r = rank({"--illumination", "none"}, metric);
  EXPECT_NE(r.err.find("descriptor.parameters.illumination: the metric was trained on \"retinex\""), std::string::npos) << r.err;
  r = rank({"--descriptor", "hist-rgb"}, metric);
  EXPECT_NE(r.err.find(metric + ": descriptor.name: the metric was trained on \"stripe\""), std::string::npos) << r.err;
  r = rank({"--distance", "euclidean"}, metric);
  EXPECT_NE(r.err.find("--distance:"), std::string::npos) << r.err;

  Json j = readJsonFile(metric);
  const std::string edited = (tmp / "edited.json").string();
  Json v = j;
  v["version"] = 2;
  writeJsonFileAtomic(edited, v);
  r = rank({}, edited);
  EXPECT_NE(r.err.find(edited + ": version: version 2 is not read by this program"), std::string::npos) << r.err;
  Json d = j;
  d["descriptor"]["parameters"]["scales"] = 2;  // another descriptor length than the metric's
  writeJsonFileAtomic(edited, d);
  r = rank({}, edited);
  EXPECT_NE(r.err.find(edited + ": descriptor.length: "), std::string::npos) << r.err;
  Json p = j;
  p["dimension"] = p["dimension"].get<int>() + 1;
  writeJsonFileAtomic(edited, p);
  r = rank({}, edited);
  EXPECT_NE(r.err.find(edited + ": projection: holds"), std::string::npos) << r.err;
  // Stripe settings without the stripe descriptor are refused, not ignored.
  r = test::runCli({"reid-crops", "--query", crops, "--gallery", crops, "--hsv-bins", "4"});
  EXPECT_NE(r.err.find("--hsv-bins:"), std::string::npos) << r.err;
}

TEST(ReidTrainCli, LearnsFromTheFusedPeopleOfADataset) {
  test::TempDir tmp;
  const std::string demo = (tmp / "demo").string(), fused = (tmp / "demo" / "mre.json").string();
  ASSERT_EQ(test::runCli({"demo", "--output", demo, "--framesets", "4", "-q"}).exitCode, 0);
  ASSERT_EQ(test::runCli({"fuse", "--dataset", demo, "--method", "mre", "--output", fused, "-q"}).exitCode, 0);
  const std::string metric = (tmp / "m.json").string();
  auto r = test::runCli({"reid-train", "--dataset", demo, "--results", fused, "--metric", "xqda", "--output", metric, "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json report = Json::parse(r.out);
  EXPECT_EQ(report["identities"], 4);  // the demo's four people
  EXPECT_GT(report["images"].get<int>(), 4 * 4);  // their views in every frame-set
  EXPECT_EQ(readJsonFile(metric)["training"]["set"], demo + " (" + fused + ")");
  r = test::runCli({"reid-train", "--dataset", demo, "--output", metric});
  EXPECT_NE(r.err.find("--results: --dataset needs the fused results"), std::string::npos) << r.err;
  r = test::runCli({"reid-train", "--dataset", demo, "--crops", demo, "--results", fused, "--output", metric});
  EXPECT_NE(r.err.find("--crops: give --crops DIR or --dataset D --results F"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace mvreid
