// Every run either completes or leaves the previous state: a disk that fills at any write of the
// run (injected: MVREID_FAIL_WRITE=N fails the N-th write with ENOSPC, for every N until the run
// gets through; and a real full tmpfs where the machine lets the test mount one), SIGTERM at any
// moment, a read-only folder. After a failure the exit is non-zero, the previous outputs are byte
// for byte what they were, and no temporary is left.

#include <fcntl.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <functional>
#include <map>
#include <thread>

#include "dataset/dataset.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"
#include "util/file_io.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

// Every file under `root` with its bytes (links as their targets, folders as "folder").
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> out;
  if (!fs::exists(root)) return out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string rel = fs::relative(it->path(), root).string();
    if (it->path().filename() == ".mvreid-lock") continue;  // the dataset's lock, rewritten by every writer
    if (it->is_symlink()) {
      out[rel] = "link -> " + fs::read_symlink(it->path()).string();
    } else if (it->is_regular_file()) {
      out[rel] = readFileBytesNotAnInput(it->path(), std::size_t{1} << 30);
    } else {
      out[rel] = "folder";
    }
  }
  return out;
}

// The names under `root` that differ between two snapshots, for messages.
std::string difference(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b) {
  std::string out;
  for (const auto& [k, v] : a)
    if (!b.count(k) || b.at(k) != v) out += " " + k;
  for (const auto& [k, v] : b)
    if (!a.count(k)) out += " +" + k;
  return out;
}

// Runs `args` with the N-th write failing, N = 1, 2, ... until the run succeeds; after each
// failure `root` must be as it was. Returns the number of writes the run makes (the last N - 1).
int failEveryWrite(const std::vector<std::string>& args, const fs::path& root, const std::string& what) {
  const auto before = snapshot(root);
  for (int n = 1; n < 400; ++n) {
    test::ScopedEnvironment fault("MVREID_FAIL_WRITE", std::to_string(n));
    const test::CommandResult r = test::runCli(args);
    if (r.exitCode == 0) return n - 1;
    EXPECT_EQ(r.exitCode, 1) << what << ", write " << n << ": " << r.err;
    if (r.err.find("No space left on device") == std::string::npos) {
      ADD_FAILURE() << what << ", write " << n << " failed for another reason: " << r.err;
      return -1;
    }
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    const auto after = snapshot(root);
    EXPECT_TRUE(after == before) << what << ", write " << n << " changed:" << difference(before, after);
    if (after != before) return -1;
  }
  ADD_FAILURE() << what << ": never succeeded";
  return -1;
}

// Starts `args`, sends SIGTERM after `delay`, and returns the exit code (128 + 15 when it was
// cancelled).
int terminatedAfter(const std::vector<std::string>& args, std::chrono::microseconds delay) {
  const fs::path cli = test::cliPath();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> argv{const_cast<char*>(cli.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(cli.c_str(), argv.data());
    ::_exit(127);
  }
  std::this_thread::sleep_for(delay);
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + WTERMSIG(status);
}

// SIGTERM at `tries` moments spread over one run's duration: each run ends either complete (exit
// 0, `root` as after an uninterrupted run) or cancelled (exit 143, `root` as before).
void terminateAtAnyMoment(const std::vector<std::string>& args, const fs::path& root, int tries,
                          const std::function<void()>& reset, const std::string& what) {
  reset();
  const auto before = snapshot(root);
  const auto start = std::chrono::steady_clock::now();
  const test::CommandResult full = test::runCli(args);
  ASSERT_EQ(full.exitCode, 0) << full.err;
  const auto duration = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start);
  const auto complete = snapshot(root);
  int cancelled = 0;
  for (int i = 0; i < tries; ++i) {
    reset();
    const auto delay = duration * i / tries;
    const int code = terminatedAfter(args, delay);
    const auto after = snapshot(root);
    if (code == 0) {
      EXPECT_TRUE(after == complete) << what << " at " << delay.count() << " us:" << difference(complete, after);
    } else {
      ++cancelled;
      EXPECT_EQ(code, 128 + SIGTERM) << what << " at " << delay.count() << " us";
      EXPECT_TRUE(after == before) << what << " at " << delay.count() << " us:" << difference(before, after);
    }
  }
  EXPECT_GT(cancelled, 0) << what << ": no run was interrupted";
}

fs::path demoIn(const fs::path& folder, const std::string& framesets = "2") {
  const auto r = test::runCli({"demo", "--output", folder.string(), "--framesets", framesets, "--size", "64x48", "-q"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return folder;
}

TEST(InterruptedRuns, PersonsEditsSurviveAFullDiskAtEveryWrite) {
  test::TempDir tmp;
  const fs::path d = demoIn(tmp / "demo");
  const int renameWrites =
      failEveryWrite({"persons", "rename", "--dataset", d.string(), "--person", "p1", "--id", "Ann"}, tmp.path(), "rename");
  EXPECT_GE(renameWrites, 2);  // dataset.json and annotations.json, then the journal
  EXPECT_TRUE(loadDataset(d, {.checkImages = false}).findPerson("Ann"));
  failEveryWrite({"persons", "add", "--dataset", d.string(), "--name", "Zoe"}, tmp.path(), "add");
  failEveryWrite({"persons", "remove", "--dataset", d.string(), "--person", "p2", "--with-annotations"}, tmp.path(), "remove");
  EXPECT_EQ(test::runCli({"validate", "--dataset", d.string()}).exitCode, 0);
}

TEST(InterruptedRuns, OutputsSurviveAFullDiskAtEveryWrite) {
  test::TempDir tmp;
  const fs::path d = demoIn(tmp / "demo");
  // A demo over a demo, an export of a folder of files, a calibration conversion.
  failEveryWrite({"demo", "--output", d.string(), "--framesets", "3", "--size", "64x48", "-q"}, tmp.path(), "demo");
  EXPECT_EQ(loadDataset(d).framesets.size(), 3u);
  const fs::path results = tmp / "fused.json";
  ASSERT_EQ(test::runCli({"fuse", "--dataset", d.string(), "--output", results.string(), "-q"}).exitCode, 0);
  failEveryWrite({"export", "--results", results.string(), "--format", "json", "--output", (tmp / "frames").string()},
                 tmp.path(), "export json");
  EXPECT_EQ(snapshot(tmp / "frames").size(), 3u);
  failEveryWrite({"export", "--results", results.string(), "--format", "trc", "--output", (tmp / "f.trc").string()},
                 tmp.path(), "export trc");
  failEveryWrite({"calib", "--input", (d / "calibration.json").string(), "--to", "opencv", "--output",
                  (tmp / "c.yml").string()},
                 tmp.path(), "calib");
}

TEST(InterruptedRuns, ARealFullDiskLeavesThePreviousDataset) {
  test::TempDir tmp;
  const fs::path disk = tmp / "disk";
  fs::create_directories(disk);
  if (::mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=600k") != 0) {
    // No mount allowed here: the injected failures above are the test.
    GTEST_SUCCEED() << "tmpfs not mountable (" << std::strerror(errno) << "); the injected full disk stands in";
    return;
  }
  struct Unmount {
    fs::path p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{disk};
  const fs::path d = demoIn(disk / "demo", "3");
  // Fill the disk to the last few kilobytes, then edit.
  std::string block(4096, 'x');
  for (int i = 0;; ++i) {
    try {
      writeFileBytes(disk / ("fill-" + std::to_string(i)), block);
    } catch (const Error&) {
      break;
    }
  }
  const auto before = snapshot(d);
  const auto r = test::runCli({"demo", "--output", d.string(), "--framesets", "20", "--size", "640x480", "-q"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_TRUE(snapshot(d) == before);
  for (const auto& e : fs::directory_iterator(disk))
    EXPECT_EQ(e.path().filename().string().find(".demo."), std::string::npos) << e.path();
}

TEST(InterruptedRuns, SigtermAtAnyMomentCompletesOrLeavesThePreviousState) {
  test::TempDir tmp;
  const fs::path d = demoIn(tmp / "demo");
  const fs::path pristine = tmp / "pristine";
  fs::copy(d, pristine, fs::copy_options::recursive);
  auto reset = [&] {
    fs::remove_all(d);
    fs::copy(pristine, d, fs::copy_options::recursive);
  };
  terminateAtAnyMoment({"persons", "rename", "--dataset", d.string(), "--person", "p1", "--id", "Ann"}, tmp.path(), 12,
                       reset, "persons rename");
  terminateAtAnyMoment({"demo", "--output", d.string(), "--framesets", "4", "--size", "64x48", "-q"}, tmp.path(), 12, reset,
                       "demo");
  reset();
  const fs::path results = tmp / "fused.json";
  ASSERT_EQ(test::runCli({"fuse", "--dataset", d.string(), "--output", results.string(), "-q"}).exitCode, 0);
  const fs::path frames = tmp / "frames";
  terminateAtAnyMoment({"export", "--results", results.string(), "--format", "json", "--output", frames.string()},
                       tmp.path(), 12, [&] { fs::remove_all(frames); }, "export json");
}

TEST(InterruptedRuns, AReadOnlyDatasetIsRefusedAndLeftAsItWas) {
  test::TempDir tmp;
  const fs::path d = demoIn(tmp / "demo");
  const auto before = snapshot(d);
  // Root writes anywhere a mode allows nothing; a read-only bind mount stops it too.
  const fs::path view = tmp / "view";
  fs::create_directories(view);
  if (::mount(d.c_str(), view.c_str(), nullptr, MS_BIND, nullptr) != 0 ||
      ::mount(nullptr, view.c_str(), nullptr, MS_BIND | MS_REMOUNT | MS_RDONLY, nullptr) != 0) {
    GTEST_SUCCEED() << "no bind mount here (" << std::strerror(errno) << ")";
    return;
  }
  struct Unmount {
    fs::path p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{view};
  auto r = test::runCli({"persons", "add", "--dataset", view.string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(view.string() + ": cannot lock the dataset for an edit: Read-only file system (the folder is read-only)"),
            std::string::npos)
      << r.err;
  r = test::runCli({"persons", "list", "--dataset", view.string()});
  EXPECT_EQ(r.exitCode, 0) << r.err;  // reading needs no lock
  EXPECT_TRUE(snapshot(d) == before);
}

}  // namespace
}  // namespace mvreid
