#include "util/file_io.hpp"

#include <sys/stat.h>

#include <gtest/gtest.h>

#include <functional>

#include "support/test_support.hpp"
#include "util/error.hpp"

using namespace mvreid;
namespace fs = std::filesystem;

namespace {
bool holds(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

TEST(FileIo, ReadingIsBoundedAndRefusesFolders) {
  test::TempDir dir;
  writeFileAtomic(dir / "a.txt", "0123456789");
  EXPECT_EQ(readFileBytes(dir / "a.txt"), "0123456789");
  EXPECT_TRUE(holds(test::errorText([&] { readFileBytes(dir / "a.txt", 4); }), "larger than 4 bytes"));
  EXPECT_TRUE(holds(test::errorText([&] { readFileBytes(dir.path()); }), "is a folder, expected a file"));
  EXPECT_TRUE(holds(test::errorText([&] { readFileBytes(dir / "missing"); }), "missing: not found"));
  // A device without end stops at the limit.
  EXPECT_TRUE(holds(test::errorText([&] { readFileBytes("/dev/zero", 1 << 16); }), "/dev/zero: is larger than 64.0 KB"));
}

TEST(FileIo, OnlyRegularFilesAreReplaced) {
  test::TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0644), 0);
  EXPECT_TRUE(holds(test::errorText([&] { writeFileAtomic(dir / "fifo", "x"); }), "is a FIFO, not a regular file"));
  EXPECT_TRUE(fs::is_fifo(dir / "fifo"));
  EXPECT_TRUE(holds(test::errorText([&] { writeFileAtomic("/dev/null", "x"); }), "/dev/null: is a character device"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  fs::create_directories(dir / "folder");
  EXPECT_TRUE(holds(test::errorText([&] { writeFileAtomic(dir / "folder", "x"); }), "is a folder"));
  fs::create_symlink("nowhere/file", dir / "dangling");
  EXPECT_TRUE(holds(test::errorText([&] { writeFileAtomic(dir / "dangling", "x"); }), "symbolic link to a missing file"));
  EXPECT_TRUE(holds(test::errorText([&] { writeFileAtomic(dir / "no" / "such" / "x.json", "x"); }), "does not exist"));
  EXPECT_TRUE(holds(test::errorText([&] { writeFileAtomic("", "x"); }), "an empty file name"));
  // Through a link to a regular file: the file changes, the link stays.
  writeFileAtomic(dir / "target.json", "old");
  fs::create_symlink("target.json", dir / "link.json");
  writeFileAtomic(dir / "link.json", "new");
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_EQ(readFileBytes(dir / "target.json"), "new");
  // Nothing stray is left beside the outputs.
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) entries += e.path().filename().string().find(".tmp") != std::string::npos;
  EXPECT_EQ(entries, 0u);
}

TEST(FileIo, ATransactionCommitsAllOrNothing) {
  test::TempDir dir;
  writeFileAtomic(dir / "a.json", "old a");
  {
    OutputTransaction t;
    t.stage(dir / "a.json", "new a");
    // The second output cannot be written: the transaction is dropped, a.json keeps its old text.
    EXPECT_THROW(t.stage(dir / "missing" / "b.json", "b"), Error);
  }
  EXPECT_EQ(readFileBytes(dir / "a.json"), "old a");
  {
    OutputTransaction t;
    t.stage(dir / "a.json", "new a");
    EXPECT_TRUE(holds(test::errorText([&] { t.stage(dir / "a.json", "again"); }), "named twice"));
  }
  OutputTransaction t;
  t.stage(dir / "a.json", "new a");
  t.stage(dir / "b.json", "new b");
  EXPECT_EQ(readFileBytes(dir / "a.json"), "old a");  // nothing visible before the commit
  EXPECT_FALSE(fs::exists(dir / "b.json"));
  t.commit();
  EXPECT_EQ(readFileBytes(dir / "a.json"), "new a");
  EXPECT_EQ(readFileBytes(dir / "b.json"), "new b");
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 2u);  // no temporary or backup left
}

TEST(FileIo, ProtectedInputsAreNeverOutputs) {
  test::TempDir dir;
  writeFileAtomic(dir / "in.json", "{}");
  protectInputs(true);
  readFileBytes(dir / "in.json");
  noteInput(dir / "later.json");  // not there yet, protected all the same
  fs::create_directories(dir / "sub");
  noteInput(dir / "sub" / "image.jpg");
  EXPECT_TRUE(holds(test::errorText([&] { writeFileAtomic(dir / "in.json", "x"); }), "in.json: is an input of this run"));
  EXPECT_TRUE(holds(test::errorText([&] { writeFileAtomic(dir / "later.json", "x"); }), "is an input of this run"));
  // The same file under another name (a link, a relative spelling) is the same input.
  fs::create_symlink("in.json", dir / "alias.json");
  EXPECT_TRUE(holds(test::errorText([&] { writeFileAtomic(dir / "alias.json", "x"); }), "is an input of this run"));
  EXPECT_TRUE(holds(test::errorText([&] { checkNotAnInput(dir / "sub", true); }), "replacing the folder would destroy it"));
  EXPECT_NO_THROW(writeFileAtomic(dir / "out.json", "x"));
  protectInputs(false);
  EXPECT_NO_THROW(writeFileAtomic(dir / "in.json", "x"));  // the studio edits its files in place
  EXPECT_EQ(readFileBytes(dir / "in.json"), "x");
}
