// Every broken input of tests/data/malformed/cases.json through the CLI: a non-zero exit
// (not a crash), one message naming the file and the reason, and no output left behind.
// A case may run on a copy of a corpus folder ("copy": {input} in its arguments) that must come
// out byte for byte as it went in, and may prepare what its output names ("fifo", "folder",
// "link" in {out}) that must be there, untouched, afterwards.

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <map>
#include <set>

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

// Every file and link under `root` with its content (a link as its target), for comparisons.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string rel = fs::relative(it->path(), root).string();
    if (it->is_symlink()) {
      out[rel] = "link -> " + fs::read_symlink(it->path()).string();
    } else if (it->is_regular_file()) {
      out[rel] = readFileBytes(it->path(), std::size_t{1} << 30);
    } else if (it->is_directory()) {
      out[rel] = "folder";
    } else {
      out[rel] = "special";
    }
  }
  return out;
}

}  // namespace

TEST_P(MalformedInput, FailsCleanlyNamingFileAndReason) {
  const MalformedCase& c = GetParam();
  const fs::path corpus = test::sourceDir() / "tests/data/malformed";
  const fs::path file = corpus / c.file;
  ASSERT_TRUE(fs::exists(file)) << file;
  test::TempDir out;
  // Inputs the run must leave as they are.
  std::set<std::string> prepared;
  std::map<std::string, std::string> inputBefore;
  const fs::path input = out / "input";
  if (c.spec.contains("copy")) {
    fs::copy(corpus / c.spec.at("copy").get<std::string>(), input, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
    inputBefore = snapshot(input);
    prepared.insert("input");
  }
  for (const auto& f : c.spec.value("fifo", Json::array())) {
    ASSERT_EQ(::mkfifo((out / f.get<std::string>()).c_str(), 0644), 0);
    prepared.insert(f.get<std::string>());
  }
  for (const auto& f : c.spec.value("folder", Json::array())) {
    fs::create_directories(out / f.get<std::string>());
    prepared.insert(f.get<std::string>());
  }
  const Json links = c.spec.value("link", Json::object());
  for (auto it = links.begin(); it != links.end(); ++it) {
    fs::create_symlink(it.value().get<std::string>(), out / it.key());
    prepared.insert(it.key());
  }
  std::vector<std::string> args;
  for (const auto& a : c.spec.at("args")) {
    std::string s = a.get<std::string>();
    s = replaceAll(s, "{file}", file.string());
    s = replaceAll(s, "{input}", input.string());
    s = replaceAll(s, "{out}", out.path().string());
    s = replaceAll(s, "{shared}", test::sharedRoot().string());
    s = replaceAll(s, "{source}", test::sourceDir().string());
    args.push_back(s);
  }
  const auto r = test::runCli(args);
  EXPECT_NE(r.exitCode, 0) << c.file;
  EXPECT_LT(r.exitCode, 128) << c.file << " crashed: " << r.err;
  // Hostile sizes are refused before anything is allocated for them.
  EXPECT_LT(r.peakKilobytes, 1024L * 1024) << c.file << ": peak memory " << r.peakKilobytes / 1024 << " MB";
  std::string message = r.err;
  while (!message.empty() && message.back() == '\n') message.pop_back();
  EXPECT_EQ(message.find('\n'), std::string::npos) << c.file << ": more than one line:\n" << r.err;
  const std::string named = c.spec.value("names", file.filename().string());
  EXPECT_NE(message.find(named), std::string::npos) << c.file << ": message does not name " << named << ": " << message;
  EXPECT_NE(message.find(c.spec.at("expect").get<std::string>()), std::string::npos)
      << c.file << ": expected \"" << c.spec.at("expect").get<std::string>() << "\" in: " << message;
  for (const auto& text : c.spec.value("absent", Json::array()))
    EXPECT_EQ(message.find(text.get<std::string>()), std::string::npos) << c.file << ": the message holds " << text << ": " << message;
  for (const auto& name : c.spec.value("outputs", Json::array()))
    EXPECT_FALSE(fs::exists(out.path() / name.get<std::string>())) << c.file << ": left " << name;
  // No stray temporary files either, and what was prepared is still there as it was.
  for (const auto& entry : fs::directory_iterator(out.path()))
    if (!prepared.count(entry.path().filename().string())) ADD_FAILURE() << c.file << ": left " << entry.path().filename();
  for (const auto& f : c.spec.value("fifo", Json::array()))
    EXPECT_TRUE(fs::is_fifo(out / f.get<std::string>())) << c.file << ": replaced the FIFO " << f;
  for (const auto& f : c.spec.value("folder", Json::array()))
    EXPECT_TRUE(fs::is_directory(out / f.get<std::string>()) && fs::is_empty(out / f.get<std::string>())) << c.file << ": touched " << f;
  for (auto it = links.begin(); it != links.end(); ++it)
    EXPECT_TRUE(fs::is_symlink(out / it.key()) && fs::read_symlink(out / it.key()) == it.value().get<std::string>())
        << c.file << ": replaced the link " << it.key();
  if (c.spec.contains("copy")) {
    const auto after = snapshot(input);
    for (const auto& [rel, bytes] : inputBefore) {
      const auto it = after.find(rel);
      if (it == after.end()) {
        ADD_FAILURE() << c.file << ": removed the input " << rel;
      } else if (it->second != bytes) {
        ADD_FAILURE() << c.file << ": changed the input " << rel;
      }
    }
    for (const auto& [rel, bytes] : after)
      if (!inputBefore.count(rel)) ADD_FAILURE() << c.file << ": added " << rel << " to the input";
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedInput, ::testing::ValuesIn(loadCases()),
                         [](const ::testing::TestParamInfo<MalformedCase>& info) {
                           // Several cases may share a file: the case number keeps names apart.
                           std::string name = info.param.file + "_" + std::to_string(info.index);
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
  EXPECT_GE(cases.size(), 120u) << summary;
  EXPECT_GE(perFormat.size(), 6u) << summary;
  for (const char* required : {"calibration/json", "calibration/opencv", "calibration/openptrack", "calibration/panoptic",
                               "calibration/campus", "calibration/qualisys", "dataset", "annotations", "model", "images", "video",
                               "outputs", "rosbag", "index_lists", "points", "results"})
    EXPECT_GE(perFormat[required], 1) << required << " has no case; " << summary;
}

TEST(MalformedCorpus, TheValidTinyModelLoads) {
  // The broken models are variants of this one; it must run, or the cases prove nothing.
  MVREID_SHARED_FILE(png, "pbd-reference/im0110.png");
  const auto r = test::runCli({"detect", "--model", (test::sourceDir() / "tests/data/malformed/model/valid_tiny.mat").string(), png.string()});
  EXPECT_EQ(r.exitCode, 0) << r.err;
}
