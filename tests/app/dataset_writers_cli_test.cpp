// Several writers of one dataset at once, through the CLI: every edit of every process is on
// disk afterwards (the dataset store's lock and transaction), and an output folder that holds
// more than the new dataset would is not replaced.

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <set>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "dataset/persons.hpp"
#include "support/test_support.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

// Runs each command line in its own process, all at once; returns how many exited 0 with
// `expected` on their standard output.
int runTogether(const std::vector<std::vector<std::string>>& commands, const std::string& expected) {
  std::vector<pid_t> children;
  for (const auto& args : commands) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      const test::CommandResult r = test::runCli(args);
      if (r.exitCode != 0) std::fprintf(stderr, "%s", r.err.c_str());
      ::_exit(r.exitCode == 0 && r.out.find(expected) != std::string::npos ? 0 : 1);
    }
    children.push_back(pid);
  }
  int succeeded = 0;
  for (const pid_t pid : children) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    succeeded += WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  return succeeded;
}

fs::path smallDemo(const test::TempDir& tmp) {
  const fs::path d = tmp / "demo";
  const auto r = test::runCli({"demo", "--output", d.string(), "--framesets", "2", "--size", "64x48", "-q"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return d;
}

Persons personsOf(const fs::path& dataset) {
  return loadDataset(dataset, {.checkImages = false, .checkImageSizes = false}).persons;
}

TEST(DatasetWritersCli, EightConcurrentAddsAllLand) {
  test::TempDir tmp;
  const fs::path d = smallDemo(tmp);
  const std::size_t before = personsOf(d).size();
  std::vector<std::vector<std::string>> adds(8, {"persons", "add", "--dataset", d.string()});
  EXPECT_EQ(runTogether(adds, "added person "), 8);
  const Persons after = personsOf(d);
  EXPECT_EQ(after.size(), before + 8);
  std::set<std::string> ids;
  for (const DatasetPerson& p : after) ids.insert(p.id);
  EXPECT_EQ(ids.size(), after.size());  // each took its own id
}

TEST(DatasetWritersCli, ConcurrentRenamesAllLandAndTheAnnotationsFollow) {
  test::TempDir tmp;
  const fs::path d = smallDemo(tmp);
  const Annotations before = loadAnnotations(d / kAnnotationsFileName);
  const Persons persons = personsOf(d);
  ASSERT_GE(persons.size(), 4u);
  std::vector<std::vector<std::string>> renames;
  for (std::size_t i = 0; i < 4; ++i)
    renames.push_back({"persons", "rename", "--dataset", d.string(), "--person", persons[i].id, "--id", persons[i].id + "2"});
  EXPECT_EQ(runTogether(renames, " is now "), 4);
  const Dataset after = loadDataset(d, {.checkImages = false, .checkImageSizes = false});
  const Annotations annotations = loadAnnotations(d / kAnnotationsFileName);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_TRUE(findPerson(after.persons, persons[i].id + "2")) << persons[i].id;
    EXPECT_EQ(annotatedViewsOf(annotations, persons[i].id + "2"), annotatedViewsOf(before, persons[i].id));
    EXPECT_EQ(annotatedViewsOf(annotations, persons[i].id), 0);
  }
  EXPECT_NO_THROW(validateAnnotations(annotations, after, "annotations.json"));
}

TEST(DatasetWritersCli, ADemoDoesNotReplaceADatasetHoldingMoreThanItWrites) {
  test::TempDir tmp;
  const fs::path d = smallDemo(tmp);
  fs::create_directories(d / "detections");
  writeFileAtomic(d / "detections" / "mine.json", "{}\n");
  const auto r = test::runCli({"demo", "--output", d.string(), "--framesets", "2", "--size", "64x48", "-q"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(d.string() + ": holds detections, which the new dataset would not: refusing to replace it"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(d / "detections" / "mine.json"));
  for (const auto& e : fs::directory_iterator(tmp.path()))
    EXPECT_EQ(e.path().filename(), "demo") << "left behind: " << e.path();
  // What the demo itself wrote is replaced without a word.
  fs::remove_all(d / "detections");
  const auto again = test::runCli({"demo", "--output", d.string(), "--framesets", "3", "--size", "64x48", "-q"});
  EXPECT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(loadDataset(d).framesets.size(), 3u);
}

}  // namespace
}  // namespace mvreid
