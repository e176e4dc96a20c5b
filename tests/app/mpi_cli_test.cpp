// mvreid fuse and detect shared among the ranks of an MPI job (`mpirun --oversubscribe -np 3`):
// rank 0 writes what a single process writes (plus "ranks"), and a rank that fails or dies
// fails the run, leaving a valid file of the frame-sets finished before it. Built only with MPI.

#ifdef MVREID_MPIEXEC

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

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

// A results file a failed run leaves: the frame-sets finished before it, never half-written and
// never the previous run's.
void expectLeftByAFailedRun(const std::string& out, std::size_t atMost) {
  const Json left = readJsonFile(out);
  EXPECT_EQ(left["schema"], "mvreid.fusion_results");
  EXPECT_FALSE(left["complete"].get<bool>());
  EXPECT_LE(left["framesets"].size(), atMost);
  EXPECT_EQ(left["ranks"], 3);
}

// A frame-set whose image cannot be read fails on the rank it is handed to: the run fails on
// rank 0 naming that rank, the frame-set and the image.
TEST_F(MpiCli, AFailingRankFailsTheRunNamingItAndTheFrameSet) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  const fs::path broken = fs::path(demo()) / "images" / "cam2" / "0003.jpg";
  // Cut short after its header: the dataset's check of image sizes passes, decoding it fails.
  fs::resize_file(broken, fs::file_size(broken) * 3 / 5);
  const std::string out = file("error.json");
  writeJsonFileAtomic(out, Json{{"previous", true}});
  const auto r = mpirun(3, {"fuse", "--dataset", demo(), "--detector", "pbd", "--model", model.string(), "--target-width",
                            "64", "--target-height", "48", "--output", out, "--quiet"});
  EXPECT_NE(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find(", frame-set 3: " + broken.string()), std::string::npos) << r.err;
  expectLeftByAFailedRun(out, 3);
}

// A rank killed mid-run (as the machine or the scheduler would) ends the job; rank 0's file
// holds what was finished before.
TEST_F(MpiCli, ARankThatDiesFailsTheRun) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  const std::string out = file("killed.json");
  writeJsonFileAtomic(out, Json{{"previous", true}});
  std::vector<std::string> args = {"--oversubscribe", "--allow-run-as-root", "-np", "3", "-x", "MVREID_RANK_MARK=1"};
  if (const char* asan = std::getenv("ASAN_OPTIONS")) {
    args.push_back("-x");
    args.push_back(std::string("ASAN_OPTIONS=") + asan + ":detect_leaks=0");
  }
  for (const std::string& a : {test::cliPath().string(), std::string("fuse"), std::string("--dataset"), demo(),
                               std::string("--detector"), std::string("pbd"), std::string("--model"), model.string(),
                               std::string("--flip"), std::string("--output"), out, std::string("--quiet")})
    args.push_back(a);
  const pid_t job = ::fork();
  ASSERT_GE(job, 0);
  if (job == 0) {
    std::vector<char*> argv{const_cast<char*>(MVREID_MPIEXEC)};
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(MVREID_MPIEXEC, argv.data());
    std::_Exit(127);
  }
  // Once rank 0 has started the run's file, kill rank 1.
  const auto rankOf = [](const fs::path& proc) {
    std::ifstream f(proc / "environ", std::ios::binary);
    const std::string env((std::istreambuf_iterator<char>(f)), {});
    if (env.find("MVREID_RANK_MARK=1") == std::string::npos) return -1;
    const auto at = env.find("OMPI_COMM_WORLD_RANK=");
    return at == std::string::npos ? -1 : std::atoi(env.c_str() + at + 21);
  };
  pid_t victim = -1;
  for (int tries = 0; tries < 60000 && victim < 0; ++tries) {
    std::error_code ec;
    const bool started = fs::exists(out, ec) && readJsonFile(out).contains("schema");
    if (started)
      for (const auto& entry : fs::directory_iterator("/proc", ec)) {
        const std::string name = entry.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        if (rankOf(entry.path()) == 1) victim = static_cast<pid_t>(std::stoi(name));
      }
    if (victim < 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GT(victim, 0) << "rank 1 was not seen";
  ::kill(victim, SIGKILL);
  int status = 0;
  ::waitpid(job, &status, 0);
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  expectLeftByAFailedRun(out, 5);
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
