// mvreid fuse and detect shared among the ranks of an MPI job (`mpirun --oversubscribe -np 3`):
// rank 0 writes what a single process writes (plus "ranks"), and a rank that fails or dies
// fails the run, leaving a valid file of the frame-sets finished before it. Built only with MPI.

#ifdef MVREID_MPIEXEC

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {

namespace fs = std::filesystem;
using test::runCli;

// mvreid on `ranks` ranks of this machine; `env` entries NAME=VALUE go to every rank. As root
// (CI) Open MPI needs --allow-run-as-root, which changes nothing for other users.
test::CommandResult mpirun(int ranks, const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
  std::vector<std::string> a = {"--oversubscribe", "--allow-run-as-root", "-np", std::to_string(ranks)};
  // Under ASan, LeakSanitizer would report Open MPI's own allocations, made in plugins whose
  // stacks its fast unwinder cannot follow (the slow one doubles the time); the fuse and detect
  // code is leak-checked in this file's single-process runs.
  if (const char* asan = std::getenv("ASAN_OPTIONS")) {
    a.push_back("-x");
    a.push_back(std::string("ASAN_OPTIONS=") + asan + ":detect_leaks=0");
  }
  for (const std::string& e : env) {
    a.push_back("-x");
    a.push_back(e);
  }
  a.push_back(test::cliPath().string());
  a.insert(a.end(), args.begin(), args.end());
  return test::runProgram(MVREID_MPIEXEC, a);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class MpiCli : public ::testing::Test {
protected:
  void SetUp() override {
    const auto r = runCli({"demo", "--output", demo(), "--framesets", "6", "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  std::string demo() const { return (tmp_ / "demo").string(); }
  std::string file(const std::string& name) const { return (tmp_ / name).string(); }
  // MRE with flips, the floor pass (two fusions around a floor from every frame-set) and
  // tracking (frame-sets linked in order): every step that is not per frame-set.
  std::vector<std::string> fuse(const std::string& output) const {
    return {"fuse", "--dataset", demo(), "--method", "mre", "--k", "4", "--flip", "--floor-pass", "--track",
            "--output", output};
  }

private:
  test::TempDir tmp_;
};

TEST_F(MpiCli, DemoFusedOnThreeRanksIsTheSingleProcessFile) {
  const auto single = runCli(fuse(file("single.json")));
  ASSERT_EQ(single.exitCode, 0) << single.err;
  const auto shared = mpirun(3, fuse(file("mpi.json")));
  ASSERT_EQ(shared.exitCode, 0) << shared.err;
  Json mpi = readJsonFile(file("mpi.json"));
  EXPECT_EQ(mpi["ranks"], 3);
  mpi.erase("ranks");
  EXPECT_EQ(mpi, readJsonFile(file("single.json")));
  EXPECT_EQ(Json::parse(shared.out)["ranks"], 3);
  EXPECT_EQ(count(shared.out, "\"output\""), 1u) << shared.out;  // one summary, rank 0's
  EXPECT_EQ(count(shared.err, "6/6 done"), 1u) << shared.err;   // one progress bar, rank 0's
}

TEST_F(MpiCli, FailingOrDyingRankFailsTheRunAndLeavesTheFrameSetsBefore) {
  for (const char* how : {"error", "abort"}) {
    SCOPED_TRACE(how);
    const std::string out = file(std::string(how) + ".json");
    writeJsonFileAtomic(out, Json{{"previous", true}});  // a previous run's file
    const auto r = mpirun(3, fuse(out), {std::string("MVREID_TEST_RANK_FAILS=3:") + how});
    EXPECT_NE(r.exitCode, 0) << r.err;
    if (std::string(how) == "error") {
      EXPECT_NE(r.err.find(", frame-set 3: failed by MVREID_TEST_RANK_FAILS"), std::string::npos) << r.err;
    }
    // Never half-written: a results file of at most the frame-sets before frame-set 3 (in
    // order, as they finished), not the previous run's complete one.
    const Json left = readJsonFile(out);
    EXPECT_EQ(left["schema"], "mvreid.fusion_results");
    EXPECT_FALSE(left["complete"].get<bool>());
    ASSERT_LE(left["framesets"].size(), 3u);
    EXPECT_EQ(left["ranks"], 3);
  }
}

// MPI lives in the plugin libmvreid_mpi.so, loaded only in a rank (the tests above run through
// it): a rank that cannot load it fails naming it, rather than redoing the whole run alone.
TEST(MpiCliPlugin, ARankWithoutThePluginFailsNamingIt) {
  test::TempDir tmp;
  const std::string missing = (tmp / "none" / "libmvreid_mpi.so").string();
  const auto r = mpirun(1, {"--version"}, {"MVREID_MPI_PLUGIN=" + missing});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("mvreid: started as a rank of an MPI job, which needs the MPI plugin libmvreid_mpi.so, which was "
                       "not found (looked for " + missing + ")"),
            std::string::npos)
      << r.err;
}

TEST(MpiCliDetect, ImagesOnThreeRanksAreTheSingleProcessOutput) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(image, "pbd-reference/im0110.png");
  std::vector<std::string> args = {"detect", "--model", model.string(), "--nms", "0.1", "--format", "json"};
  for (const char* name : {"im0110", "im0111"})
    args.push_back((image.parent_path() / (std::string(name) + ".png")).string());
  const auto single = runCli(args);
  ASSERT_EQ(single.exitCode, 0) << single.err;
  const auto shared = mpirun(3, args);
  ASSERT_EQ(shared.exitCode, 0) << shared.err;
  EXPECT_EQ(shared.out, single.out);
  EXPECT_EQ(Json::parse(single.out).size(), 2u);
}

TEST(MpiCliPanoptic, FrameSetsOfTheRealDetectorOnThreeRanksAreTheSingleProcessFile) {
  MVREID_SHARED_FILE(calib, "data/panoptic-demo/camera_parameters.json");
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  test::TempDir tmp;
  const std::string pan = (tmp / "pan").string();
  auto r = runCli({"import", "panoptic", calib.parent_path().string(), "--cameras", "00_03,00_06,00_12,00_13,00_23",
                   "--output", pan});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // Two frame-sets, one per worker, with the README's HD options. Under the sanitizers, where the
  // detector is 20-30 times slower, one frame-set at half the size without the flipped pass: an
  // eighth of the detector's work, the same path through the ranks.
  const bool lean = test::leanRealDataTests();
  const auto fuse = [&](const std::string& output) {
    std::vector<std::string> a = {"fuse", "--dataset", pan, "--method", "mre", "--detector", "pbd", "--model",
                                  model.string(), "--nms", "0.1", "--candidates", "10", "--robust-joints", "--quiet",
                                  "--output", output};
    for (const std::string& o : lean ? std::vector<std::string>{"--target-width", "213", "--target-height", "120",
                                                                "--framesets", "0"}
                                     : std::vector<std::string>{"--target-width", "426", "--target-height", "240",
                                                                "--flip", "--framesets", "0-1"})
      a.push_back(o);
    return a;
  };
  r = runCli(fuse((tmp / "single.json").string()));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = mpirun(3, fuse((tmp / "mpi.json").string()));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Json mpi = readJsonFile(tmp / "mpi.json");
  EXPECT_EQ(mpi["ranks"], 3);
  mpi.erase("ranks");
  const Json single = readJsonFile(tmp / "single.json");
  EXPECT_EQ(mpi, single);
  EXPECT_EQ(single["framesets"].size(), lean ? 1u : 2u);
}

}  // namespace
}  // namespace mvreid

#endif
