// mvreid fuse and eval-pose on the built-in demo with the simulated detector.

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "dataset/dataset.hpp"
#include "pose/parts_detector.hpp"
#include "pose/parts_model.hpp"
#include "skeleton/skeleton.hpp"
#include "support/test_support.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {

namespace fs = std::filesystem;
using test::runCli;

class FuseCli : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir();
    const auto r = runCli({"demo", "--output", (dir() / "demo").string(), "--framesets", "3", "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static const test::TempDir& dir() { return *dir_; }
  static std::string demo() { return (dir() / "demo").string(); }

private:
  static test::TempDir* dir_;
};
test::TempDir* FuseCli::dir_ = nullptr;

TEST_F(FuseCli, FusesEveryFrameSetAndEvaluates) {
  const std::string out = (dir() / "mre.json").string();
  auto r = runCli({"fuse", "--dataset", demo(), "--method", "mre", "--flip", "--output", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("fuse ["), std::string::npos);  // the progress bar
  // The floor from the fused people alone: the demo's floor is z = 0, the standing ankle 0.04 H
  // above it and swinging ones up to about 0.2 m (the plane is that of the ankles near the
  // floor); its people are 1.53-1.88 m tall (H) with the head joint at H.
  const Json summary = Json::parse(r.out);
  ASSERT_TRUE(summary["floor"].is_object()) << r.out;
  const Json& floor = summary["floor"];
  EXPECT_GT(floor["normal"][2].get<double>(), std::cos(5 * M_PI / 180));
  EXPECT_GT(floor["offset_m"].get<double>(), -0.16);
  EXPECT_LT(floor["offset_m"].get<double>(), -0.02);
  EXPECT_GT(floor["stature_m"]["min"].get<double>(), 0.9 * 1.53 * 0.96);
  EXPECT_LT(floor["stature_m"]["max"].get<double>(), 1.1 * 1.88);
  EXPECT_EQ(floor["implausible_people"].size(), 0u) << floor.dump();  // everyone walks on the floor
  const Json j0 = readJsonFile(out);
  ASSERT_TRUE(j0.contains("floor"));  // the results file holds the same floor
  EXPECT_EQ(j0["floor"]["normal"], floor["normal"]);
  EXPECT_EQ(j0["floor"]["offset_m"], floor["offset_m"]);
  const Json j = readJsonFile(out);
  EXPECT_EQ(j["schema"], "mvreid.fusion_results");
  EXPECT_EQ(j["detector"], "simulated");
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_EQ(j["fusion"]["method"], "mre");
  EXPECT_TRUE(j["fusion"]["flip_aware"].get<bool>());
  ASSERT_EQ(j["framesets"].size(), 3u);
  for (const auto& f : j["framesets"]) {
    EXPECT_GE(f["people"].size(), 2u);
    EXPECT_LE(f["people"].size(), 4u);  // the demo has four people
  }
  const std::string best = (dir() / "best.json").string();
  r = runCli({"fuse", "--dataset", demo(), "--method", "best", "--quiet", "--output", best});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet hides the progress bar

  const std::string evalJson = (dir() / "eval.json").string(), csv = (dir() / "pictures.csv").string();
  r = runCli({"eval-pose", "--dataset", demo(), "--results", out, best, "--radius", "30", "--json", evalJson, "--csv",
              csv});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("synthetic demo"), std::string::npos);
  EXPECT_NE(r.out.find("single_camera_best"), std::string::npos);
  EXPECT_NE(r.out.find("mre+flip"), std::string::npos);
  const Json e = readJsonFile(evalJson);
  EXPECT_EQ(e["radius_px"], 30.0);
  ASSERT_EQ(e["series"].size(), 3u);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("frameset,camera,person,", 0), 0u);

  // Against a reference run instead of the annotations: a run is its own reference exactly (every
  // person at distance 0, nobody else), the best detections' fusion is not in every frame-set.
  const std::string refJson = (dir() / "ref.json").string(), refCsv = (dir() / "ref.csv").string();
  r = runCli({"eval-pose", "--dataset", demo(), "--reference", out, "--results", out, best, "--json", refJson, "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json ref = readJsonFile(refJson);
  ASSERT_EQ(ref["runs"].size(), 2u);
  const Json& self = ref["runs"][0];
  EXPECT_EQ(self["right"], 3);
  EXPECT_EQ(self["others"], 0);
  for (const auto& f : self["framesets"]) {
    EXPECT_EQ(f["matched"], f["reference_people"]);
    for (const auto& d : f["nearest_m"]) EXPECT_EQ(d.get<double>(), 0.0);
  }
  EXPECT_EQ(ref["runs"][1]["detector"], "simulated");
  r = runCli({"eval-pose", "--dataset", demo(), "--reference", out, "--results", best, "--csv", refCsv});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("other people"), std::string::npos) << r.out;
  std::ifstream refIn(refCsv);
  std::getline(refIn, header);
  EXPECT_EQ(header, "frameset,people,reference_people,matched,others,right,nearest_m");
  r = runCli({"eval-pose", "--dataset", demo(), "--reference", out, "--results", out, best, "--csv", refCsv});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("--csv"), std::string::npos) << r.err;
}

TEST_F(FuseCli, BadInputFailsWithAClearMessageAndWritesNothing) {
  const fs::path out = dir() / "never.json";
  auto r = runCli({"fuse", "--dataset", demo(), "--method", "median", "--output", out.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("--method"), std::string::npos) << r.err;
  r = runCli({"fuse", "--dataset", demo(), "--framesets", "0,99", "--output", out.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("frame-set 99"), std::string::npos) << r.err;
  r = runCli({"fuse", "--dataset", demo(), "--detector", "pbd", "--output", out.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("--model"), std::string::npos) << r.err;
  r = runCli({"fuse", "--dataset", (dir() / "nowhere").string(), "--output", out.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("nowhere"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));

  // A dataset with a missing image is rejected before anything is written.
  const fs::path broken = dir() / "broken";
  fs::copy(demo(), broken, fs::copy_options::recursive);
  const Json d = readJsonFile(broken / kDatasetFileName);
  const std::string image = d["framesets"][1]["images"].begin()->get<std::string>();
  fs::remove(broken / image);
  r = runCli({"fuse", "--dataset", broken.string(), "--output", out.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find(fs::path(image).filename().string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));

  // Results evaluated against another recording of the same cameras and frame-set indices.
  const fs::path good = dir() / "good.json";
  r = runCli({"fuse", "--dataset", demo(), "--output", good.string(), "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const fs::path later = dir() / "later";
  fs::copy(demo(), later, fs::copy_options::recursive);
  Json shifted = readJsonFile(later / kDatasetFileName);
  for (auto& f : shifted["framesets"]) f["timestamp"] = f["timestamp"].get<double>() + 100.0;
  writeJsonFileAtomic(later / kDatasetFileName, shifted);
  r = runCli({"eval-pose", "--dataset", later.string(), "--results", good.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("frame-set 0: timestamp"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("another recording"), std::string::npos) << r.err;
  r = runCli({"reid", "--dataset", later.string(), "--gallery", "0", "--results", good.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("frame-set 0: timestamp"), std::string::npos) << r.err;

  r = runCli({"eval-pose", "--dataset", demo(), "--results", (dir() / "missing.json").string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
}

// Fused people that nobody annotated near them are counted, not an error: eval-pose reports how
// many annotated people it matched (none here, the annotations moved 400 px) and how many are
// mirrored; only results with no annotated person in their frame-sets are refused.
TEST_F(FuseCli, EvalPoseNeverFailsWhilePeopleAreThereToCompare) {
  const fs::path moved = dir() / "moved";
  fs::copy(demo(), moved, fs::copy_options::recursive);
  Json a = readJsonFile(moved / "annotations.json");
  for (auto& item : a["annotations"])
    for (auto& [name, joint] : item["joints"].items())
      if (joint.is_array()) joint[0] = joint[0].get<double>() + 400.0;
  writeJsonFileAtomic(moved / "annotations.json", a);
  const fs::path fused = dir() / "moved-fused.json", json = dir() / "moved-eval.json";
  auto r = runCli({"fuse", "--dataset", demo(), "--quiet", "--output", fused.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = runCli({"eval-pose", "--dataset", moved.string(), "--results", fused.string(), "--json", json.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json e = readJsonFile(json);
  EXPECT_GT(e["annotated_people"].get<int>(), 0);
  EXPECT_EQ(e["matched_people"], 0);
  ASSERT_EQ(e["people"].size(), 1u);
  EXPECT_EQ(e["people"][0]["mirrored"], 0);
  EXPECT_NE(r.out.find("0 of " + std::to_string(e["annotated_people"].get<int>()) + " annotated people matched"), std::string::npos)
      << r.out;
  // The same results on the demo's own annotations: every person matched, none mirrored.
  r = runCli({"eval-pose", "--dataset", demo(), "--results", fused.string(), "--json", json.string(), "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json own = readJsonFile(json);
  EXPECT_EQ(own["matched_people"], own["annotated_people"]);
  EXPECT_EQ(own["people"][0]["mirrored"], 0);
  // No annotated person in the results' frame-sets: nothing to compare.
  a["annotations"] = Json::array();
  writeJsonFileAtomic(moved / "annotations.json", a);
  r = runCli({"eval-pose", "--dataset", moved.string(), "--results", fused.string()});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("no annotated person"), std::string::npos) << r.err;
}

TEST_F(FuseCli, InterruptLeavesAValidPartialFile) {
  const fs::path big = dir() / "big";
  auto r = runCli({"demo", "--output", big.string(), "--framesets", "20", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const fs::path out = dir() / "partial.json";
  const std::string cli = test::cliPath().string();
  std::vector<std::string> args = {cli,   "fuse", "--dataset", big.string(), "--method", "mre", "--flip", "--k",
                                   "20",  "--quiet", "--output", out.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execv(cli.c_str(), argv.data());
    ::_exit(127);
  }
  // Interrupt once the first frame-set is on disk.
  bool sent = false;
  for (int i = 0; i < 3000 && !sent; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!fs::exists(out)) continue;
    try {
      if (!readJsonFile(out)["framesets"].empty()) {
        ::kill(pid, SIGINT);
        sent = true;
      }
    } catch (...) {
      // Never torn (atomic writes), but keep polling if a read races the rename.
    }
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(sent);
  ASSERT_TRUE(WIFEXITED(status));
  const Json j = readJsonFile(out);  // valid JSON
  if (WEXITSTATUS(status) == 130) {
    EXPECT_FALSE(j["complete"].get<bool>());
    EXPECT_FALSE(j.contains("floor"));  // only a complete run has one
    EXPECT_GE(j["framesets"].size(), 1u);
    EXPECT_LT(j["framesets"].size(), 20u);
  } else {
    // The run finished before the signal arrived.
    EXPECT_EQ(WEXITSTATUS(status), 0);
    EXPECT_TRUE(j["complete"].get<bool>());
  }
}

}  // namespace
}  // namespace mvreid

namespace mvreid {
namespace {

// The real detector on one Panoptic frame-set (5 HD views): the pbd path end to end, with the
// detection options of the real-data tests. Every person's best detection in every view must be
// one of the candidates the library's detector returns for that image with the same options.
TEST(FuseCliPbd, FusesPanopticWithThePartsDetectorsOptions) {
  MVREID_SHARED_FILE(source, "data/panoptic-demo/camera_parameters.json");
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  test::TempDir dir;
  auto r = test::runCli({"import", "panoptic", source.parent_path().string(), "--output", (dir / "pan").string(),
                         "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string out = (dir / "fused.json").string();
  r = test::runCli({"fuse", "--dataset", (dir / "pan").string(), "--method", "mre", "--flip", "--detector", "pbd",
                    "--model", model.string(), "--framesets", "0", "--target-width", "426", "--target-height", "240",
                    "--nms", "0.1", "--candidates", "10", "--robust-joints", "--quiet", "--output", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json j = readJsonFile(out);
  EXPECT_EQ(j["detector"], "pbd");
  EXPECT_EQ(j["detector_options"]["nms"].get<double>(), 0.1);
  EXPECT_EQ(j["detector_options"]["candidates"].get<int>(), 10);
  EXPECT_EQ(j["detector_options"]["target_width"].get<double>(), 426.0);
  EXPECT_TRUE(j["fusion"]["robust_joints"].get<bool>());
  EXPECT_TRUE(j["complete"].get<bool>());
  ASSERT_EQ(j["framesets"].size(), 1u);
  const auto& people = j["framesets"][0]["people"];
  ASSERT_GE(people.size(), 1u);

  const Dataset d = loadDataset(dir / "pan");
  const PartsDetector detector(readPartsModel(model.string()));
  DetectOptions detect;
  detect.targetWidth = 426;
  detect.targetHeight = 240;
  detect.nms = true;
  detect.nmsOverlap = 0.1;
  detect.topK = 10;
  std::map<std::string, ViewCandidates> candidates;
  for (const auto& cam : d.cameras) {
    candidates[cam] = detector.detect(loadDatasetImage(d, d.framesets[0], cam), detect);
    EXPECT_LE(candidates[cam].size(), 10u);
  }
  int checked = 0;
  for (const auto& p : people) {
    int used = 0;
    for (const auto& [cam, view] : p["views"].items()) {
      used += view["used"].get<bool>();
      if (!view.contains("best_detection")) continue;
      double nearest = 1e9;
      for (const auto& c : candidates.at(cam)) {
        double worst = 0.0;
        for (int jt = 0; jt < kJointCount; ++jt) {
          const Json& xy = view["best_detection"][std::string(jointName(jt))];
          if (xy.is_null()) continue;
          worst = std::max(worst, (Eigen::Vector2d(xy[0].get<double>(), xy[1].get<double>()) - c.skeleton.joints[jt]).norm());
        }
        nearest = std::min(nearest, worst);
      }
      EXPECT_LT(nearest, 1e-3) << cam;
      ++checked;
    }
    EXPECT_GE(used, 2);
    EXPECT_FALSE(p["skeleton3d"]["neck"].is_null());
  }
  EXPECT_GE(checked, 2);
}

// --search fast picks the tuple the exact search picks for every person of the demo; the file
// and the summary say which search ran and that each answer is proven optimal (the demo's
// spaces are small enough for the fast search's exact check), auto runs the exact search there.
TEST_F(FuseCli, FastSearchAgreesWithTheExactSearchAndSaysSo) {
  std::map<std::string, Json> files, summaries;
  for (const std::string mode : {"exact", "fast", "auto"}) {
    const std::string out = (dir() / ("search-" + mode + ".json")).string();
    const auto r = runCli({"fuse", "--dataset", demo(), "--flip", "--search", mode, "--quiet", "--output", out});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    summaries[mode] = Json::parse(r.out)["search"];
    files[mode] = readJsonFile(out);
    EXPECT_EQ(files[mode]["fusion"]["search"], mode);
  }
  int people = 0;
  for (std::size_t f = 0; f < files["exact"]["framesets"].size(); ++f) {
    const Json& exact = files["exact"]["framesets"][f]["people"];
    const Json& fast = files["fast"]["framesets"][f]["people"];
    ASSERT_EQ(exact.size(), fast.size()) << "frame-set " << f;
    for (std::size_t i = 0; i < exact.size(); ++i, ++people) {
      EXPECT_EQ(exact[i]["search"]["strategy"], "exact");
      EXPECT_EQ(fast[i]["search"]["strategy"], "fast");
      EXPECT_TRUE(fast[i]["search"]["certified"].get<bool>());
      EXPECT_EQ(fast[i]["search"]["gap_px"].get<double>(), 0.0);
      EXPECT_EQ(files["auto"]["framesets"][f]["people"][i]["search"]["strategy"], "exact");
      for (auto it = exact[i]["views"].begin(); it != exact[i]["views"].end(); ++it) {
        EXPECT_EQ((*it)["candidate"], fast[i]["views"][it.key()]["candidate"]) << "frame-set " << f << " " << it.key();
        EXPECT_EQ((*it)["mirrored"], fast[i]["views"][it.key()]["mirrored"]) << "frame-set " << f << " " << it.key();
      }
      EXPECT_EQ(exact[i]["total_error_px"], fast[i]["total_error_px"]);
    }
  }
  EXPECT_GE(people, 6);
  EXPECT_EQ(summaries["fast"]["people_fast"], people);
  EXPECT_EQ(summaries["fast"]["certified"], people);
  EXPECT_EQ(summaries["fast"]["max_gap_px"], 0.0);
  EXPECT_EQ(summaries["auto"]["people_exact"], people);
  EXPECT_EQ(summaries["exact"]["mode"], "exact");

  const auto r = runCli({"fuse", "--dataset", demo(), "--search", "greedy", "--output", (dir() / "never.json").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--search"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("exact, fast or auto"), std::string::npos) << r.err;
}

// Detector options belong to the pbd detector and must be in range.
TEST_F(FuseCli, RejectsDetectorOptionsThatCannotApply) {
  const std::string out = (dir() / "never.json").string();
  auto r = runCli({"fuse", "--dataset", demo(), "--nms", "0.1", "--output", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--nms"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--detector pbd only"), std::string::npos) << r.err;
  r = runCli({"fuse", "--dataset", demo(), "--detector", "pbd", "--model", "m.mat", "--noise", "2", "--output", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--noise"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--detector simulated only"), std::string::npos) << r.err;
  r = runCli({"fuse", "--dataset", demo(), "--detector", "pbd", "--model", "m.mat", "--nms", "1.5", "--output", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--nms"), std::string::npos) << r.err;
  r = runCli({"fuse", "--dataset", demo(), "--detector", "pbd", "--model", "m.mat", "--target-height", "4", "--output", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--target-height"), std::string::npos) << r.err;
  r = runCli({"fuse", "--dataset", demo(), "--detector", "pbd", "--model", "m.mat", "--scales", "1,-2", "--output", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--scales"), std::string::npos) << r.err;
  r = runCli({"fuse", "--dataset", demo(), "--scales", "1,2", "--output", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--detector pbd only"), std::string::npos) << r.err;
  r = runCli({"fuse", "--dataset", demo(), "--up", "+z", "--output", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("--up"), std::string::npos) << r.err;
  for (const char* views : {"-1", "1", "4"}) {  // a person is triangulated from 2 views; the demo has 3 cameras
    r = runCli({"fuse", "--dataset", demo(), "--min-views", views, "--output", out});
    EXPECT_EQ(r.exitCode, 1) << views;
    EXPECT_NE(r.err.find("--min-views"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(out));

  // The simulated detector's noise and probabilities, and seeds, must make sense too.
  const std::vector<std::pair<std::string, std::string>> simulated = {
      {"--noise", "-1"}, {"--noise", "inf"}, {"--swap", "2"}, {"--outlier", "-0.1"}, {"--outlier", "nan"}, {"--seed", "-1"}};
  for (const auto& [option, value] : simulated) {
    r = runCli({"fuse", "--dataset", demo(), option, value, "--output", out});
    EXPECT_NE(r.exitCode, 0) << option << " " << value;
    EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  r = runCli({"demo", "--output", (dir() / "never").string(), "--seed", "-1"});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("--seed"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "never"));
}

}  // namespace
}  // namespace mvreid
