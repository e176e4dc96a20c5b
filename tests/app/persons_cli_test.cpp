// mvreid persons on a real import: a fresh Panoptic dataset lists nobody, and people are
// added, named, described, re-identified, merged and removed with the annotations following.

#include <gtest/gtest.h>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "dataset/persons.hpp"
#include "support/test_support.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

Persons personsOf(const fs::path& dataset) {
  DatasetLoadOptions load;
  load.checkImages = false;
  return loadDataset(dataset, load).persons;
}

TEST(PersonsCli, PeopleOfAFreshPanopticImport) {
  MVREID_SHARED_FILE(calib, "data/panoptic-demo/camera_parameters.json");
  test::TempDir tmp;
  const fs::path d = tmp / "pan";
  auto r = test::runCli({"import", "panoptic", calib.parent_path().string(), "--output", d.string(), "--cameras",
                         "00_03,00_06,00_12,00_13,00_23", "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // An import leaves nobody listed, and that is a valid dataset.
  r = test::runCli({"persons", "list", "--dataset", d.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(Json::parse(r.out), Json::array());
  EXPECT_EQ(test::runCli({"validate", "--dataset", d.string()}).exitCode, 0);

  for (int i = 0; i < 3; ++i) ASSERT_EQ(test::runCli({"persons", "add", "--dataset", d.string()}).exitCode, 0);
  r = test::runCli({"persons", "add", "--dataset", d.string(), "--id", "A"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find((d / "dataset.json").string() + ": person \"A\": id: already a person of the dataset"), std::string::npos) << r.err;
  ASSERT_EQ(test::runCli({"persons", "rename", "--dataset", d.string(), "--person", "A", "--name", "Ann"}).exitCode, 0);
  ASSERT_EQ(test::runCli({"persons", "describe", "--dataset", d.string(), "--person", "B", "--description", "red top"}).exitCode, 0);
  EXPECT_EQ(personsOf(d), (Persons{{"A", "Ann", ""}, {"B", "", "red top"}, {"C", "", ""}}));
  // Nothing else in dataset.json changed.
  EXPECT_EQ(loadDataset(d).framesets.size(), 5u);

  // Annotations of A and B share a view of frame-set 0; C has one view of its own.
  Annotations a;
  setJoint(a, 0, "00_03", "A", 0, {100, 100, Visibility::Visible});
  setJoint(a, 0, "00_03", "B", 0, {300, 100, Visibility::Visible});
  setJoint(a, 0, "00_06", "B", 0, {310, 100, Visibility::Visible});
  setJoint(a, 1, "00_06", "C", 1, {400, 200, Visibility::Visible});
  saveAnnotations(a, d / kAnnotationsFileName);

  r = test::runCli({"persons", "merge", "--dataset", d.string(), "--person", "B", "--into", "A"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("both are annotated in frame-set 0, camera \"00_03\""), std::string::npos) << r.err;
  ASSERT_EQ(test::runCli({"persons", "merge", "--dataset", d.string(), "--person", "C", "--into", "A"}).exitCode, 0);
  EXPECT_TRUE(findAnnotation(loadAnnotations(d / kAnnotationsFileName), 1, "00_06", "A"));

  ASSERT_EQ(test::runCli({"persons", "rename", "--dataset", d.string(), "--person", "B", "--id", "bea"}).exitCode, 0);
  EXPECT_EQ(annotationsOfPerson(loadAnnotations(d / kAnnotationsFileName), 0, "bea").size(), 2u);

  r = test::runCli({"persons", "remove", "--dataset", d.string(), "--person", "bea"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("has 2 annotated views; --with-annotations"), std::string::npos) << r.err;
  ASSERT_EQ(test::runCli({"persons", "remove", "--dataset", d.string(), "--person", "bea", "--with-annotations"}).exitCode, 0);
  EXPECT_EQ(personsOf(d), (Persons{{"A", "Ann", ""}}));
  EXPECT_EQ(loadAnnotations(d / kAnnotationsFileName).items.size(), 2u);

  r = test::runCli({"persons", "list", "--dataset", d.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(Json::parse(r.out)[0]["annotated_views"], 2);
  r = test::runCli({"validate", "--dataset", d.string()});
  EXPECT_EQ(r.exitCode, 0) << r.err;
}

}  // namespace
}  // namespace mvreid
