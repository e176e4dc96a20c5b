// mvreid detect and mvreid pck against the original detector's reference outputs.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <matio.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pose/kernel_variant.hpp"
#include "support/test_support.hpp"

namespace {

using mvreid::test::runCli;

std::vector<std::vector<double>> parseCsv(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> r;
    std::stringstream ss(line);
    std::string t;
    while (std::getline(ss, t, ',')) r.push_back(std::stod(t));
    rows.push_back(r);
  }
  return rows;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `mvreid detect --nms 0.1 --top 0` csv output against the reference's NMS rows (1-based).
void expectReferenceNms(const std::string& out, const std::filesystem::path& ref) {
  const auto got = parseCsv(out);
  const auto want = parseCsv(slurp(ref));
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].size(), 132u);
    for (int p = 0; p < 26; ++p) {
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[i][5 * p + c], want[i][5 * p + c] - 1, 0.01);
      EXPECT_EQ(got[i][5 * p + 4], want[i][5 * p + 4] - 1) << "mixture of part " << p + 1;
    }
    EXPECT_EQ(got[i][130], want[i][130] - 1);
    EXPECT_NEAR(got[i][131], want[i][131], 1e-3);
  }
}

TEST(DetectCli, NmsCsvMatchesReferenceZeroBased) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(png, "pbd-reference/im0124.png");
  MVREID_SHARED_FILE(ref, "pbd-reference/im0124.nms.csv");
  const auto r = runCli({"detect", "--model", model.string(), "--nms", "0.1", "--top", "0", png.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  expectReferenceNms(r.out, ref);
}

// MVREID_KERNELS picks the kernel variant: one other than the default (the next fastest this
// CPU runs) still gives the reference's detections; a name that is no variant fails, naming
// the variable.
TEST(DetectCli, KernelVariantFromTheEnvironment) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(png, "pbd-reference/im0125.png");
  MVREID_SHARED_FILE(ref, "pbd-reference/im0125.nms.csv");
  const auto& variants = mvreid::supportedKernelVariants();
  const char* other = mvreid::kernelVariantName(variants[variants.size() >= 2 ? variants.size() - 2 : 0]);
  const std::vector<std::string> args{"detect", "--model", model.string(), "--nms", "0.1", "--top", "0", png.string()};
  ::setenv("MVREID_KERNELS", other, 1);
  const auto chosen = runCli(args);
  ::setenv("MVREID_KERNELS", "avx3", 1);
  const auto unknown = runCli(args);
  ::unsetenv("MVREID_KERNELS");
  ASSERT_EQ(chosen.exitCode, 0) << other << ": " << chosen.err;
  expectReferenceNms(chosen.out, ref);
  EXPECT_NE(unknown.exitCode, 0);
  EXPECT_NE(unknown.err.find("MVREID_KERNELS"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("avx3"), std::string::npos) << unknown.err;
}

TEST(DetectCli, JsonHasJointsInProjectOrderAndTiming) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(png, "pbd-reference/im0110.png");
  MVREID_SHARED_FILE(ref, "pbd-reference/im0110.nms.csv");
  const auto r = runCli({"detect", "--model", model.string(), "--top", "3", "--format", "json", "--timing", png.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 1u);
  const auto& cands = j[0]["candidates"];
  ASSERT_EQ(cands.size(), 3u);
  EXPECT_GE(cands[0]["score"].get<double>(), cands[1]["score"].get<double>());
  // The best candidate is the reference's best; joints are part box centres: head <- part 1,
  // left ankle <- part 26.
  const auto want = parseCsv(slurp(ref));
  ASSERT_FALSE(want.empty());
  EXPECT_NEAR(cands[0]["score"].get<double>(), want[0][131], 1e-3);
  const auto& joints = cands[0]["joints"];
  ASSERT_EQ(joints.size(), 14u);
  EXPECT_EQ(joints[0]["name"], "head");
  EXPECT_EQ(joints[13]["name"], "left_ankle");
  EXPECT_NEAR(joints[0]["x"].get<double>(), (want[0][0] + want[0][2]) / 2 - 1, 0.01);
  EXPECT_NEAR(joints[13]["y"].get<double>(), (want[0][5 * 25 + 1] + want[0][5 * 25 + 3]) / 2 - 1, 0.01);
  EXPECT_EQ(cands[0]["parts"].size(), 26u);
  for (const char* stage : {"pyramid", "filters", "messages", "backtrack", "total"})
    EXPECT_TRUE(j[0]["timing_ms"].contains(stage)) << stage;
}

TEST(DetectCli, UnreadableImageOrModelFailsNamingIt) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  mvreid::test::TempDir tmp;
  const auto bad = tmp / "broken.png";
  std::ofstream(bad) << "not an image";
  auto r = runCli({"detect", "--model", model.string(), bad.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("broken.png"), std::string::npos) << r.err;
  r = runCli({"detect", "--model", (tmp / "missing.mat").string(), bad.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("missing.mat"), std::string::npos) << r.err;
}

// Options no detection can use fail before the model is read (the model here does not exist,
// so an error naming it would mean the options went unchecked), naming the option.
TEST(DetectCli, UnusableOptionsFailNamingTheOption) {
  mvreid::test::TempDir tmp;
  const auto image = tmp / "image.png";
  std::ofstream(image) << "never read";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--nms", "1.5"}, "--nms"},          {{"--nms", "0"}, "--nms"},
      {{"--threads", "0"}, "--threads"},    {{"--downscale", "--target-height", "8"}, "--target-height"},
      {{"--top", "-1"}, "--top"},
      {{"--downscale", "--scales", "1,0"}, "--scales"},
      {{"--downscale", "--scales", "1,inf"}, "--scales"},
      {{"--scales", "1,1.5"}, "--scales"},  // scales of the target size need --downscale
      {{"--downscale", "--target-height", "20", "--scales", "0.5,1"}, "--target-height"},  // 10 px at 0.5
  };
  for (const auto& [options, named] : cases) {
    std::vector<std::string> args = {"detect", "--model", (tmp / "missing.mat").string()};
    args.insert(args.end(), options.begin(), options.end());
    args.push_back(image.string());
    const auto r = runCli(args);
    EXPECT_NE(r.exitCode, 0) << options[0];
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("missing.mat"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

}  // namespace


namespace {

// PCK of the original's own best detections (reference NMS rows) on the PARSE test images of
// the reference set, computed here from labels.mat, against `mvreid pck` on the same images.
TEST(PckCli, MatchesOriginalDetectionsOnReferenceImages) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(labels, "data/parse/labels.mat");
  const std::vector<int> ids = {110, 111, 117, 124, 125};
  mvreid::test::TempDir parse;
  std::filesystem::create_symlink(labels, parse / "labels.mat");
  std::vector<std::vector<double>> best;
  for (int id : ids) {
    char name[32];
    std::snprintf(name, sizeof name, "im%04d", id);
    MVREID_SHARED_FILE(png, std::string("pbd-reference/") + name + ".png");
    MVREID_SHARED_FILE(ref, std::string("pbd-reference/") + name + ".nms.csv");
    // The lossless PNG the reference was computed on, under the dataset's name (decoders go by content).
    std::filesystem::create_symlink(png, parse / (std::string(name) + ".jpg"));
    best.push_back(parseCsv(slurp(ref)).at(0));
  }
  // Ground truth straight from the file: ptsAll is 14 x 2 x 305, 1-based.
  mat_t* mat = Mat_Open(labels.c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr);
  matvar_t* pts = Mat_VarRead(mat, "ptsAll");
  ASSERT_NE(pts, nullptr);
  const auto* d = static_cast<const double*>(pts->data);
  // PARSE joint order <- parts (1-based) of the README's mapping.
  const int partOf[14] = {14, 12, 10, 22, 24, 26, 7, 5, 3, 15, 17, 19, 2, 1};
  const char* names[14] = {"right_ankle", "right_knee",     "right_hip",     "left_hip",   "left_knee",
                           "left_ankle",  "right_wrist",    "right_elbow",   "right_shoulder", "left_shoulder",
                           "left_elbow",  "left_wrist",     "neck",          "head_top"};
  double expected[2][14] = {};
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const int i = ids[k] - 1;
    double gx[14], gy[14];
    double lx = 1e9, ly = 1e9, hx = -1e9, hy = -1e9;
    for (int j = 0; j < 14; ++j) {
      gx[j] = d[j + 14 * (0 + 2 * i)] - 1;
      gy[j] = d[j + 14 * (1 + 2 * i)] - 1;
      lx = std::min(lx, gx[j]);
      ly = std::min(ly, gy[j]);
      hx = std::max(hx, gx[j]);
      hy = std::max(hy, gy[j]);
    }
    const double size = std::max(hx - lx, hy - ly);
    for (int j = 0; j < 14; ++j) {
      const double* b = best[k].data() + 5 * (partOf[j] - 1);
      const double px = (b[0] + b[2]) / 2 - 1, py = (b[1] + b[3]) / 2 - 1;
      const double dist = std::hypot(px - gx[j], py - gy[j]);
      if (dist <= 0.1 * size) expected[0][j] += 1.0 / ids.size();
      if (dist <= 0.2 * size) expected[1][j] += 1.0 / ids.size();
    }
  }
  Mat_VarFree(pts);
  Mat_Close(mat);

  const auto r = runCli({"pck", "--model", model.string(), "--parse", parse.path().string(), "--images",
                         "110,111,117,124,125"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["images"], 5);
  double mean[2] = {};
  for (int a = 0; a < 2; ++a) {
    const auto& per = j["pck"][a == 0 ? "alpha_0.1" : "alpha_0.2"]["per_joint"];
    for (int k = 0; k < 14; ++k) {
      EXPECT_NEAR(per[names[k]].get<double>(), expected[a][k], 1e-9) << names[k] << " alpha " << (a + 1) * 0.1;
      mean[a] += expected[a][k] / 14;
    }
    EXPECT_NEAR(j["pck"][a == 0 ? "alpha_0.1" : "alpha_0.2"]["mean"].get<double>(), mean[a], 1e-9);
  }
  EXPECT_TRUE(j["pcp"].contains("endpoint_rule"));
  EXPECT_TRUE(j["pcp"].contains("average_endpoint_rule"));
  EXPECT_EQ(j["pcp"]["endpoint_rule"]["per_stick"].size(), 10u);
}

}  // namespace

// The whole PARSE test split (images 101-305). Yang & Ramanan (PAMI 2013) report an average
// PCK@0.1 of 72.9 for their detector on it; a port with parity lands near that (OpenCV's JPEG
// decoding may differ slightly from MATLAB's), and a wrong port would not.
TEST(PckCli, FullTestSplitNearThePublishedAccuracy) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(parse, "data/parse/labels.mat");
  // The sanitizer build runs the first 40 test images: the published mean is not asserted on
  // that subset, what holds for every subset is.
  const bool lean = mvreid::test::leanRealDataTests();
  const auto r = lean ? runCli({"pck", "--model", model.string(), "--parse", parse.parent_path().string(), "--images", "101-140"})
                      : runCli({"pck", "--model", model.string(), "--parse", parse.parent_path().string(), "--split", "test"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["images"].get<int>(), lean ? 40 : 205);
  const double pck01 = j["pck"]["alpha_0.1"]["mean"].get<double>();
  const double pck02 = j["pck"]["alpha_0.2"]["mean"].get<double>();
  std::printf("PCK@0.1 %.3f, PCK@0.2 %.3f over %d images\n", pck01, pck02, j["images"].get<int>());
  if (!lean) {
    EXPECT_NEAR(pck01, 0.729, 0.03);
  }
  EXPECT_GE(pck02, pck01);
  // Head and shoulders are found far more reliably than wrists, as in the paper.
  const auto& per = j["pck"]["alpha_0.1"]["per_joint"];
  EXPECT_GT(per["head_top"].get<double>(), per["right_wrist"].get<double>() + 0.2);
  EXPECT_GT(per["left_shoulder"].get<double>(), per["left_wrist"].get<double>() + 0.2);
}
