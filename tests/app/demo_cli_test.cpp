// mvreid demo through the command line: writes a loadable, labelled dataset; deterministic per seed.

#include <gtest/gtest.h>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "support/test_support.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

TEST(DemoCli, WritesTheSyntheticDemo) {
  test::TempDir tmp;
  const auto r = test::runCli({"demo", "--output", (tmp / "demo").string(), "--seed", "3", "--framesets", "4", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json summary = Json::parse(r.out);
  EXPECT_EQ(summary["synthetic"], "synthetic demo");
  EXPECT_EQ(summary["framesets"], 4);
  const Dataset d = loadDataset(tmp / "demo");
  EXPECT_EQ(d.synthetic, "synthetic demo");
  EXPECT_EQ(d.cameras.size(), 3u);
  EXPECT_EQ(d.persons.size(), 4u);
  EXPECT_TRUE(fs::exists(tmp / "demo" / "ground_truth.json"));
  EXPECT_FALSE(loadAnnotations(tmp / "demo" / "annotations.json").items.empty());

  // Same seed, same bytes.
  const auto again = test::runCli({"demo", "-o", (tmp / "again").string(), "--seed", "3", "--framesets", "4", "-q"});
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(readFileBytes(tmp / "demo" / "annotations.json"), readFileBytes(tmp / "again" / "annotations.json"));
  EXPECT_EQ(readFileBytes(tmp / "demo" / "images/cam2/0003.jpg"), readFileBytes(tmp / "again" / "images/cam2/0003.jpg"));
}

TEST(DemoCli, RefusesToReplaceOtherFolders) {
  test::TempDir tmp;
  fs::create_directories(tmp / "work");
  writeFileAtomic(tmp / "work" / "thesis.txt", "precious");
  const auto r = test::runCli({"demo", "--output", (tmp / "work").string(), "-q", "--framesets", "1"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("not a dataset folder"), std::string::npos) << r.err;
  EXPECT_EQ(readFileBytes(tmp / "work" / "thesis.txt"), "precious");
  const auto missing = test::runCli({"demo"});
  EXPECT_NE(missing.exitCode, 0);
}

}  // namespace
}  // namespace mvreid
