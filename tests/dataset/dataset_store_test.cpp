// The dataset store: one writer at a time (an OS lock per dataset, a bounded wait naming the
// holder), the files of one edit all or nothing (a journal completes an edit whose process was
// killed after its commit point; one killed before it changed nothing), and a writer that read
// an older version refused instead of writing over the newer one.

#include "dataset/dataset_store.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <set>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "dataset/persons.hpp"
#include "dataset/two_camera_dataset.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"
#include "util/file_io.hpp"
#include "util/temporary_file.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

std::string readText(const fs::path& p) { return readFileBytesNotAnInput(p); }

void writeText(const fs::path& p, const std::string& text) { writeFileAtomic(p, text); }

// Files whose name marks them as a temporary or the journal of the store.
std::vector<std::string> leftovers(const fs::path& folder) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (name.find(".mvreid-tmp-") != std::string::npos || name == kDatasetJournalFileName) found.push_back(name);
  }
  return found;
}

// The two-camera dataset, saved into `folder`.
Dataset smallDataset(const fs::path& folder) {
  Dataset d = test::twoCameraDataset(folder, "store");
  saveDataset(d, folder);
  return d;
}

// Runs `child` in a forked process; returns its exit status as waitpid reports it.
template <typename F>
int inChild(F&& child) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    int code = 0;
    try {
      code = child();
    } catch (...) {
      code = 100;
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(DatasetStore, ASecondWriterWaitsThenFailsNamingTheDatasetAndTheHolder) {
  test::TempDir tmp;
  const fs::path folder = tmp.path();
  DatasetStore held(folder);
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const int status = inChild([&] {
    ::close(fds[0]);
    const std::string e = test::errorText([&] { DatasetStore other(folder, 0.2); });
    const bool written = ::write(fds[1], e.data(), e.size()) == static_cast<ssize_t>(e.size());
    return written ? 0 : 1;
  });
  ::close(fds[1]);
  char buffer[512] = {};
  const ssize_t n = ::read(fds[0], buffer, sizeof buffer - 1);
  ::close(fds[0]);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const std::string message(buffer, n > 0 ? static_cast<std::size_t>(n) : 0);
  EXPECT_EQ(message, folder.string() + ": is being changed by another process (pid " + std::to_string(::getpid()) +
                         "); waited 0.2 s for it to finish: try again when it has");
}

TEST(DatasetStore, TheLockIsFreeOnceTheHolderIsGone) {
  test::TempDir tmp;
  { DatasetStore first(tmp.path()); }
  // A holder killed while holding it: the OS releases its lock with the process.
  const pid_t pid = ::fork();
  if (pid == 0) {
    DatasetStore store(tmp.path());
    ::raise(SIGKILL);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_NO_THROW(DatasetStore(tmp.path(), 0.5));
}

TEST(DatasetStore, AnEditIsAllOrNothingOnAFullDisk) {
  test::TempDir tmp;
  writeText(tmp / "a.json", "old a\n");
  writeText(tmp / "b.json", "old b\n");
  for (long failing = 1; failing <= 3; ++failing) {
    DatasetStore store(tmp.path());
    store.write("a.json", "new a\n");
    store.write("sub/b.json", "new sub b\n");
    store.write("b.json", "new b\n");
    failWriteAt(failing);
    const std::string e = test::errorText([&] { store.commit(); });
    failWriteAt(0);
    EXPECT_NE(e.find("cannot write: No space left on device"), std::string::npos) << e;
    EXPECT_EQ(readText(tmp / "a.json"), "old a\n");
    EXPECT_EQ(readText(tmp / "b.json"), "old b\n");
    EXPECT_FALSE(fs::exists(tmp / "sub" / "b.json"));
    EXPECT_EQ(leftovers(tmp.path()), std::vector<std::string>{}) << "failing write " << failing;
  }
  // With two files, the third write is the journal's.
  {
    DatasetStore store(tmp.path());
    store.write("a.json", "new a\n");
    store.write("b.json", "new b\n");
    failWriteAt(3);
    EXPECT_NE(test::errorText([&] { store.commit(); }).find(kDatasetJournalFileName), std::string::npos);
    failWriteAt(0);
    EXPECT_EQ(readText(tmp / "a.json"), "old a\n");
    EXPECT_EQ(leftovers(tmp.path()), std::vector<std::string>{});
  }
  DatasetStore store(tmp.path());
  store.write("a.json", "new a\n");
  store.remove("b.json");
  store.commit();
  EXPECT_EQ(readText(tmp / "a.json"), "new a\n");
  EXPECT_FALSE(fs::exists(tmp / "b.json"));
  EXPECT_EQ(leftovers(tmp.path()), std::vector<std::string>{});
}

// The step at which the child kills itself (set before fork, read by the probe in the child).
std::string gKillStep;
std::size_t gKillApplied = 0;

void killAt(const char* step, std::size_t applied) {
  if (gKillStep == step && applied == gKillApplied) ::raise(SIGKILL);
}

TEST(DatasetStore, AKilledEditIsCompletedOrUndoneByTheNextOpen) {
  struct Case {
    const char* step;
    std::size_t applied;
    bool done;  // whether the edit has happened once the next store opened the folder
  };
  for (const Case c : {Case{"staged", 0, false}, Case{"journal", 0, true}, Case{"applied", 1, true},
                       Case{"applied", 2, true}, Case{"applied", 3, true}}) {
    test::TempDir tmp;
    writeText(tmp / "dataset.json", "old dataset\n");
    writeText(tmp / "annotations.json", "old annotations\n");
    writeText(tmp / "gone.json", "removed by the edit\n");
    gKillStep = c.step;
    gKillApplied = c.applied;
    DatasetStore::setCommitProbe(killAt);
    const int status = inChild([&] {
      DatasetStore store(tmp.path());
      store.write("dataset.json", "new dataset\n");
      store.write("annotations.json", "new annotations\n");
      store.remove("gone.json");
      store.commit();
      return 0;
    });
    DatasetStore::setCommitProbe(nullptr);
    ASSERT_TRUE(WIFSIGNALED(status)) << c.step << " " << c.applied;
    DatasetStore next(tmp.path());
    EXPECT_EQ(next.recovered(), c.done) << c.step << " " << c.applied;
    EXPECT_EQ(readText(tmp / "dataset.json"), c.done ? "new dataset\n" : "old dataset\n") << c.step << " " << c.applied;
    EXPECT_EQ(readText(tmp / "annotations.json"), c.done ? "new annotations\n" : "old annotations\n");
    EXPECT_EQ(fs::exists(tmp / "gone.json"), !c.done);
    EXPECT_EQ(leftovers(tmp.path()), std::vector<std::string>{}) << c.step << " " << c.applied;
  }
}

TEST(DatasetStore, AJournalThatPointsOutsideTheDatasetIsRefused) {
  test::TempDir tmp;
  writeText(tmp / kDatasetJournalFileName,
            R"({"schema": "mvreid.journal", "version": 1, "files": [{"target": "../x", "remove": true}]})");
  const std::string e = test::errorText([&] { DatasetStore store(tmp.path()); });
  EXPECT_EQ(e, (tmp / kDatasetJournalFileName).string() + ": file 1: target: not a path inside the dataset folder");
}

TEST(DatasetStore, AWriterThatReadAnOlderVersionIsRefused) {
  test::TempDir tmp;
  writeText(tmp / "annotations.json", "read by the studio\n");
  const FileVersion read = currentFileVersion(tmp / "annotations.json");
  EXPECT_EQ(read, fileVersionOf("read by the studio\n"));
  EXPECT_FALSE(currentFileVersion(tmp / "missing.json").exists);
  {  // another process edits it meanwhile
    DatasetStore other(tmp.path());
    other.write("annotations.json", "edited by the CLI\n");
    other.commit();
  }
  DatasetStore store(tmp.path());
  store.expect("annotations.json", read);
  store.write("annotations.json", "the studio's stale copy\n");
  try {
    store.commit();
    FAIL() << "a stale edit was committed";
  } catch (const StaleDataset& e) {
    EXPECT_EQ(e.changed(), std::vector<fs::path>{"annotations.json"});
    EXPECT_EQ(e.file(), (tmp / "annotations.json").string());
  }
  EXPECT_EQ(readText(tmp / "annotations.json"), "edited by the CLI\n");
  EXPECT_EQ(leftovers(tmp.path()), std::vector<std::string>{});
}

// Eight processes each make 100 edits of one dataset at once, each edit a person added to
// dataset.json and an annotation of theirs added to annotations.json: all 800 are on disk after,
// and every annotation names a listed person.
TEST(DatasetStore, EightProcessesOfAHundredEditsLoseNothing) {
  test::TempDir tmp;
  smallDataset(tmp.path());
  constexpr int kProcesses = 8, kEdits = 100;
  std::vector<pid_t> children;
  for (int p = 0; p < kProcesses; ++p) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      int code = 0;
      try {
        for (int i = 0; i < kEdits; ++i) {
          DatasetStore store(tmp.path(), 120);
          Dataset d = loadDataset(tmp.path(), {.checkImages = false, .checkImageSizes = false});
          const Persons saved = d.persons;
          Annotations a;
          if (fs::exists(tmp / kAnnotationsFileName)) a = loadAnnotations(tmp / kAnnotationsFileName);
          const std::string id = addPerson(d.persons, {"w" + std::to_string(p) + "-" + std::to_string(i), "", ""});
          setJoint(a, i % 2, p % 2 ? "camA" : "camB", id, i % 14, {1.0 + p, 1.0 + i % 40, Visibility::Visible});
          stageAnnotatedDataset(store, d, saved, a, tmp / kAnnotationsFileName);
          store.commit();
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "writer %d: %s\n", p, e.what());
        code = 1;
      }
      ::_exit(code);
    }
    children.push_back(pid);
  }
  for (const pid_t pid : children) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  const Dataset d = loadDataset(tmp.path(), {.checkImages = false, .checkImageSizes = false});
  const Annotations a = loadAnnotations(tmp / kAnnotationsFileName);
  std::set<std::string> ids;
  for (const DatasetPerson& person : d.persons) ids.insert(person.id);
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(kProcesses * kEdits));
  for (int p = 0; p < kProcesses; ++p)
    for (int i = 0; i < kEdits; ++i) {
      const std::string id = "w" + std::to_string(p) + "-" + std::to_string(i);
      EXPECT_TRUE(ids.count(id)) << id;
      const PersonAnnotation* item = findAnnotation(a, i % 2, p % 2 ? "camA" : "camB", id);
      ASSERT_TRUE(item) << id;
      EXPECT_EQ(item->joints[i % 14], (JointAnnotation{1.0 + p, 1.0 + i % 40, Visibility::Visible})) << id;
    }
  EXPECT_EQ(a.items.size(), static_cast<std::size_t>(kProcesses * kEdits));
  EXPECT_NO_THROW(validateAnnotations(a, d, "annotations.json"));
  EXPECT_EQ(leftovers(tmp.path()), std::vector<std::string>{});
}

}  // namespace
}  // namespace mvreid
