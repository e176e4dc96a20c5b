// Every broken input of tests/data/malformed/cases.json through the CLI: a non-zero exit
// (not a crash), one message naming the file and the reason, and no output left behind.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "support/test_support.hpp"
#include "util/json_file.hpp"

using namespace mvreid;
namespace fs = std::filesystem;

namespace {

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size())) s.replace(pos, from.size(), to);
  return s;
}

struct MalformedCase {
  std::string file;
  Json spec;
};

std::vector<MalformedCase> loadCases() {
  const fs::path root = test::sourceDir() / "tests/data/malformed";
  const Json manifest = readJsonFile(root / "cases.json");
  std::vector<MalformedCase> out;
  for (const auto& c : manifest.at("cases")) out.push_back({c.at("file").get<std::string>(), c});
  return out;
}

class MalformedInput : public ::testing::TestWithParam<MalformedCase> {};

}  // namespace

TEST_P(MalformedInput, FailsCleanlyNamingFileAndReason) {
  const MalformedCase& c = GetParam();
  const fs::path file = test::sourceDir() / "tests/data/malformed" / c.file;
  ASSERT_TRUE(fs::exists(file)) << file;
  test::TempDir out;
  std::vector<std::string> args;
  for (const auto& a : c.spec.at("args")) {
    std::string s = a.get<std::string>();
    s = replaceAll(s, "{file}", file.string());
    s = replaceAll(s, "{out}", out.path().string());
    s = replaceAll(s, "{shared}", test::sharedRoot().string());
    s = replaceAll(s, "{source}", test::sourceDir().string());
    args.push_back(s);
  }
  const auto r = test::runCli(args);
  EXPECT_NE(r.exitCode, 0) << c.file;
  EXPECT_LT(r.exitCode, 128) << c.file << " crashed: " << r.err;
  std::string message = r.err;
  while (!message.empty() && message.back() == '\n') message.pop_back();
  EXPECT_EQ(message.find('\n'), std::string::npos) << c.file << ": more than one line:\n" << r.err;
  EXPECT_NE(message.find(file.filename().string()), std::string::npos) << c.file << ": message does not name the file: " << message;
  EXPECT_NE(message.find(c.spec.at("expect").get<std::string>()), std::string::npos)
      << c.file << ": expected \"" << c.spec.at("expect").get<std::string>() << "\" in: " << message;
  for (const auto& name : c.spec.value("outputs", Json::array()))
    EXPECT_FALSE(fs::exists(out.path() / name.get<std::string>())) << c.file << ": left " << name;
  // No stray temporary files either.
  for (const auto& entry : fs::directory_iterator(out.path())) ADD_FAILURE() << c.file << ": left " << entry.path().filename();
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedInput, ::testing::ValuesIn(loadCases()),
                         [](const ::testing::TestParamInfo<MalformedCase>& info) {
                           std::string name = info.param.file;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

TEST(MalformedCorpus, TheValidBaseDatasetPasses) {
  // The broken datasets and annotations are variants of this one: it must itself be accepted,
  // or every case would fail for the wrong reason.
  test::TempDir out;
  const auto r = test::runCli({"export-coco", "--dataset", (test::sourceDir() / "tests/data/malformed/dataset/valid").string(),
                               "--output", (out / "coco.json").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json coco = readJsonFile(out / "coco.json");
  ASSERT_EQ(coco.at("annotations").size(), 1u);
  ASSERT_GE(coco.at("images").size(), 1u);
  EXPECT_EQ(coco.at("images")[0].at("width"), 64);
  EXPECT_EQ(coco.at("images")[0].at("height"), 48);
}

TEST(MalformedCorpus, CoversEveryFormat) {
  // The format of a case is its folder, and for calibrations the reader named by the file's prefix.
  std::map<std::string, int> perFormat;
  const auto cases = loadCases();
  for (const auto& c : cases) {
    const fs::path p(c.file);
    std::string format = p.begin()->string();
    if (format == "calibration") {
      const std::string name = p.filename().string();
      const std::string prefix = name.substr(0, name.find('_'));
      for (const char* known : {"json", "opencv", "openptrack", "panoptic", "campus", "qualisys"})
        if (prefix == known) format += "/" + prefix;
    }
    ++perFormat[format];
  }
  std::string summary;
  for (const auto& [format, n] : perFormat) summary += format + "=" + std::to_string(n) + " ";
  EXPECT_GE(cases.size(), 50u) << summary;
  EXPECT_GE(perFormat.size(), 6u) << summary;
  for (const char* required : {"calibration/json", "calibration/opencv", "calibration/openptrack", "calibration/panoptic",
                               "calibration/campus", "calibration/qualisys", "dataset", "annotations", "model", "images", "video"})
    EXPECT_GE(perFormat[required], 1) << required << " has no case; " << summary;
}

TEST(MalformedCorpus, TheValidTinyModelLoads) {
  // The broken models are variants of this one; it must run, or the cases prove nothing.
  MVREID_SHARED_FILE(png, "pbd-reference/im0110.png");
  const auto r = test::runCli({"detect", "--model", (test::sourceDir() / "tests/data/malformed/model/valid_tiny.mat").string(), png.string()});
  EXPECT_EQ(r.exitCode, 0) << r.err;
}
