// What the CLI's main does for every subcommand (app/cli/main.cpp): standard output written only
// on success and checked, signals that stop a run leave no staging folder, "-" for stdout, and
// index lists clamped to the dataset. The refusals themselves are cases of the malformed corpus.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <filesystem>
#include <thread>

#include "support/test_support.hpp"
#include "util/json_file.hpp"

using namespace mvreid;
namespace fs = std::filesystem;

namespace {

const fs::path kRecording = test::sourceDir() / "tests/data/malformed/outputs/recording";

std::vector<char*> argvOf(const std::string& exe, const std::vector<std::string>& args) {
  std::vector<char*> argv{const_cast<char*>(exe.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  return argv;
}

// Runs the CLI with its standard output on `stdoutPath` (such as /dev/full) and its standard
// error in `err`; returns the exit code.
int runWithStdout(const std::vector<std::string>& args, const char* stdoutPath, std::string* err) {
  test::TempDir tmp;
  const fs::path errPath = tmp / "stderr";
  const std::string exe = test::cliPath().string();
  auto argv = argvOf(exe, args);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out = ::open(stdoutPath, O_WRONLY);
    const int e = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(e, 2);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (err) *err = readFileBytes(errPath);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Starts the CLI, sends `signal` once `ready` holds (or after a timeout), returns the exit code.
int interruptWhen(const std::vector<std::string>& args, int signal, const std::function<bool()>& ready) {
  const std::string exe = test::cliPath().string();
  auto argv = argvOf(exe, args);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  while (!ready() && std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, signal);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool hasStaging(const fs::path& folder) {
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().filename().string().find(".partial-") != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(CliMain, StandardOutputThatCannotBeWrittenFailsTheCommand) {
  // Every command that writes results to standard output, onto a full disk.
  const std::string calibration = (kRecording / "calibration.json").string();
  const std::vector<std::vector<std::string>> commands = {
      {"export-coco", "--dataset", kRecording.string()},
      {"validate", "--dataset", kRecording.string()},
      {"calib", "--input", calibration, "--output", "-"},
      {"project", "--calibration", calibration, "--points3d",
       (test::sourceDir() / "tests/data/malformed/points/points3d.json").string()},
      {"detect", "--model", (test::sourceDir() / "tests/data/malformed/model/valid_tiny.mat").string(), "--format", "json",
       (kRecording / "images/a/0000.jpg").string()},
  };
  for (const auto& args : commands) {
    std::string err;
    const int code = runWithStdout(args, "/dev/full", &err);
    EXPECT_NE(code, 0) << args[0];
    EXPECT_LT(code, 128) << args[0];
    EXPECT_NE(err.find("standard output: cannot write: No space left on device"), std::string::npos) << args[0] << ": " << err;
    // The same command succeeds where its output can go.
    EXPECT_EQ(runWithStdout(args, "/dev/null", &err), 0) << args[0] << ": " << err;
  }
}

TEST(CliMain, AFailedRunPrintsNothingOnStandardOutput) {
  // detect prints the first image's rows, then meets a broken second image: nothing is printed.
  const auto r = test::runCli({"detect", "--model", (test::sourceDir() / "tests/data/malformed/model/valid_tiny.mat").string(),
                               (kRecording / "images/a/0000.jpg").string(),
                               (test::sourceDir() / "tests/data/malformed/images/scan_cut.jpg").string()});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("scan_cut.jpg: JPEG data is corrupt"), std::string::npos) << r.err;
}

TEST(CliMain, DashWritesToStandardOutput) {
  const auto r = test::runCli({"calib", "--input", (kRecording / "calibration.json").string(), "--output", "-"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json rig = parseJson(r.out, "stdout");
  EXPECT_EQ(rig.at("schema"), "mvreid.calibration");
  EXPECT_EQ(rig.at("cameras").size(), 2u);
}

TEST(CliMain, RangesAreClampedToTheFrameSetsTheDatasetHas) {
  test::TempDir out;
  const auto r = test::runCli({"fuse", "--dataset", kRecording.string(), "--method", "best", "--framesets", "0-2147483647",
                               "--output", (out / "f.json").string(), "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readJsonFile(out / "f.json").at("framesets").size(), 2u);
}

TEST(CliMain, SignalsStopImportsAndTheDemoWithoutLeavingStaging) {
  for (const int signal : {SIGINT, SIGTERM}) {
    test::TempDir out;
    // Interrupted while it renders: the staging folder exists, the dataset does not yet.
    const int code = interruptWhen({"demo", "--output", (out / "demo").string(), "--framesets", "400", "--quiet"}, signal,
                                   [&] { return hasStaging(out.path()); });
    EXPECT_EQ(code, 128 + signal);
    EXPECT_FALSE(hasStaging(out.path())) << "signal " << signal;
    EXPECT_FALSE(fs::exists(out / "demo")) << "signal " << signal;
  }
}

TEST(CliMain, StagingOfAKilledRunIsRemovedByTheNextOne) {
  test::TempDir out;
  // A staging folder whose process no longer exists (Linux's pid_max is at most 2^22).
  const fs::path abandoned = out / ".demo.partial-2147483000-1";
  fs::create_directories(abandoned / "images");
  const auto r = test::runCli({"demo", "--output", (out / "demo").string(), "--framesets", "2", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_FALSE(fs::exists(abandoned));
  EXPECT_TRUE(fs::exists(out / "demo" / "dataset.json"));
}
