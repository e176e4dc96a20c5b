// Crash safety of the annotation store: a child process edits and saves annotations in a
// loop and is killed with SIGKILL at random moments; after every kill the file on disk must
// parse and hold the last or the one-before-last saved state, never a torn file.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <thread>

#include "dataset/annotations.hpp"
#include "support/kill_check.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"

using namespace mvreid;
namespace fs = std::filesystem;

namespace {

// The state after edit n: joint n % 14 of person "p<n % 3>" moved, and the edit count in `source`.
void applyEdit(Annotations& a, long n) {
  JointAnnotation j;
  j.x = static_cast<double>(n % 640);
  j.y = static_cast<double>((n * 7) % 480);
  j.visibility = n % 5 == 0 ? Visibility::Occluded : Visibility::Visible;
  setJoint(a, static_cast<int>(n % 20), "cam" + std::to_string(n % 3), "p" + std::to_string(n % 3), static_cast<int>(n % 14), j);
  a.source = "edit " + std::to_string(n);
}

long editCountOf(const Annotations& a) {
  if (a.source.rfind("edit ", 0) != 0) return -1;
  return std::stol(a.source.substr(5));
}

// Runs in the child: edit, save, report the saved edit count on the pipe; forever.
[[noreturn]] void editLoop(const fs::path& file, int reportFd, long start) {
  Annotations a = start > 0 ? loadAnnotations(file) : Annotations{};
  for (long n = start + 1;; ++n) {
    applyEdit(a, n);
    saveAnnotations(a, file);
    if (::write(reportFd, &n, sizeof n) != sizeof n) ::_exit(3);
  }
}

}  // namespace

TEST(AnnotationsKill, SigkillNeverLeavesATornFile) {
  test::TempDir tmp;
  const fs::path file = tmp / "annotations.json";
  std::mt19937 rng(2024);
  // The kill comes at a random moment after the child's first completed save, so every life
  // makes progress however slow fsync is on a loaded machine, and kills land anywhere in the
  // save cycle (mid-write, mid-fsync, mid-rename, between saves).
  std::uniform_int_distribution<int> delayUs(0, 20000);
  const int kills = 900;
  long lastSaved = 0;
  int killedMidSave = 0;
  for (int k = 0; k < kills; ++k) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(fds[0]);
      try {
        editLoop(file, fds[1], lastSaved);
      } catch (...) {
        ::_exit(2);
      }
    }
    ::close(fds[1]);
    long first = 0;
    ASSERT_EQ(::read(fds[0], &first, sizeof first), static_cast<ssize_t>(sizeof first)) << "kill " << k << ": child died before saving";
    long reported = first;
    std::this_thread::sleep_for(std::chrono::microseconds(delayUs(rng)));
    ASSERT_TRUE(test::killAndReap(pid)) << "kill " << k << ": the child exited by itself";
    // Every report that reached the pipe is a save that completed.
    long n = 0;
    while (::read(fds[0], &n, sizeof n) == sizeof n) reported = n;
    ::close(fds[0]);

    // The file is exactly the state after the last reported save, or after one more whose
    // rename landed just before the kill.
    std::vector<Annotations> expected(2);
    for (long e = 1; e <= reported; ++e) applyEdit(expected[0], e);
    expected[1] = expected[0];
    applyEdit(expected[1], reported + 1);
    const test::SavedStateMatch match = test::matchSavedState(file, expected);
    ASSERT_TRUE(match.index) << "kill " << k << " (last reported save " << reported << "): " << match.error;
    const long count = reported + static_cast<long>(*match.index);
    ASSERT_EQ(editCountOf(loadAnnotations(file)), count);
    killedMidSave += count == reported + 1;
    lastSaved = count;
    // No temporary files pile up beyond the one a killed save may leave.
    EXPECT_LE(test::removeSaveTemporaries(file), 1) << "kill " << k;
    int others = 0;
    for (const auto& entry : fs::directory_iterator(tmp.path())) others += entry.path() != file;
    EXPECT_EQ(others, 0) << "kill " << k;
  }
  EXPECT_GE(lastSaved, kills) << "every life saves at least once";
  RecordProperty("kills", kills);
  RecordProperty("edits", static_cast<int>(lastSaved));
  std::printf("%d kills, %ld edits saved, %d kills landed between rename and report\n", kills, lastSaved, killedMidSave);
}
