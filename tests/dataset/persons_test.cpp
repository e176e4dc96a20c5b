#include "dataset/persons.hpp"

#include <gtest/gtest.h>

#include "dataset/two_camera_dataset.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"
#include "util/file_io.hpp"
#include "util/temporary_file.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

Annotations twoPeople() {
  Annotations a;
  setJoint(a, 0, "camA", "A", 0, {10, 20, Visibility::Visible});
  setJoint(a, 0, "camB", "A", 1, {11, 21, Visibility::Visible});
  setJoint(a, 1, "camA", "B", 2, {12, 22, Visibility::Occluded});
  return a;
}

TEST(Persons, IdsAreLettersAndChecked) {
  Persons p;
  EXPECT_EQ(nextPersonId(p), "A");
  EXPECT_EQ(addPerson(p, {}), "A");
  EXPECT_EQ(addPerson(p, {"", "Bea", "red coat"}), "B");
  EXPECT_EQ(p.back().description, "red coat");
  EXPECT_EQ(personLabel(p.back()), "Bea");
  EXPECT_EQ(personLabel(p.front()), "A");
  for (int i = 0; i < 24; ++i) addPerson(p, {});
  EXPECT_EQ(p.back().id, "Z");
  EXPECT_EQ(nextPersonId(p), "AA");
  EXPECT_NE(errorOf([&] { addPerson(p, {"B", "", ""}); }).find("person \"B\": id: already a person"), std::string::npos);
  EXPECT_NE(errorOf([&] { addPerson(p, {" x", "", ""}); }).find("starts or ends with a space"), std::string::npos);
  EXPECT_NE(errorOf([&] { addPerson(p, {"a\tb", "", ""}); }).find("control characters"), std::string::npos);
  EXPECT_NE(errorOf([&] { addPerson(p, {std::string(65, 'x'), "", ""}); }).find("longer than 64"), std::string::npos);
  EXPECT_EQ(p.size(), 26u);  // nothing added by the refused calls
}

TEST(Persons, NameDescribeAndNewIdKeepAnnotationsConsistent) {
  Persons p = {{"A", "", ""}, {"B", "", ""}};
  Annotations a = twoPeople();
  setPersonName(p, "A", "Alice");
  setPersonDescription(p, "A", "blue shirt");
  EXPECT_EQ(p[0], (DatasetPerson{"A", "Alice", "blue shirt"}));
  EXPECT_NE(errorOf([&] { setPersonName(p, "Q", "x"); }).find("person \"Q\": id: no such person"), std::string::npos);

  EXPECT_EQ(changePersonId(p, a, "A", "alice"), 2);
  EXPECT_EQ(p[0].id, "alice");
  EXPECT_TRUE(findAnnotation(a, 0, "camA", "alice"));
  EXPECT_TRUE(findAnnotation(a, 0, "camB", "alice"));
  EXPECT_FALSE(findAnnotation(a, 0, "camA", "A"));
  EXPECT_NE(errorOf([&] { changePersonId(p, a, "alice", "B"); }).find("already a person"), std::string::npos);
  EXPECT_EQ(annotatedViewsOf(a, "alice"), 2);
}

TEST(Persons, MergeMovesViewsAndRefusesTwoSkeletonsInOneView) {
  Persons p = {{"A", "", ""}, {"B", "", ""}, {"C", "", ""}};
  Annotations a = twoPeople();
  setJoint(a, 0, "camA", "C", 5, {30, 40, Visibility::Visible});
  // A and C share a view: merging them would put two skeletons on one identity.
  const Persons keepP = p;
  const Annotations keepA = a;
  const std::string e = errorOf([&] { mergePersons(p, a, "C", "A"); });
  EXPECT_NE(e.find("both are annotated in frame-set 0, camera \"camA\""), std::string::npos) << e;
  EXPECT_EQ(p, keepP);
  EXPECT_EQ(a.items, keepA.items);

  EXPECT_EQ(mergePersons(p, a, "B", "A"), 1);
  EXPECT_FALSE(findPerson(p, "B"));
  ASSERT_TRUE(findAnnotation(a, 1, "camA", "A"));
  EXPECT_EQ(findAnnotation(a, 1, "camA", "A")->joints[2], (JointAnnotation{12, 22, Visibility::Occluded}));
  EXPECT_NE(errorOf([&] { mergePersons(p, a, "A", "A"); }).find("into itself"), std::string::npos);
}

TEST(Persons, RemoveDropsTheirAnnotations) {
  Persons p = {{"A", "", ""}, {"B", "", ""}};
  Annotations a = twoPeople();
  EXPECT_EQ(removePerson(p, a, "A"), 2);
  EXPECT_EQ(p.size(), 1u);
  EXPECT_EQ(a.items.size(), 1u);
  EXPECT_EQ(a.items.front().person, "B");
}

Dataset datasetIn(const fs::path& folder) { return test::twoCameraDataset(folder, "persons"); }

TEST(Persons, DescriptionRoundTripsThroughDatasetJson) {
  test::TempDir tmp;
  Dataset d = datasetIn(tmp.path());
  d.persons = {{"A", "Alice", "blue shirt"}, {"B", "", ""}};
  const Dataset back = datasetFromJson(datasetToJson(d), "dataset.json");
  EXPECT_EQ(back.persons, d.persons);
  EXPECT_FALSE(datasetToJson(d)["persons"][1].contains("description"));  // unset stays out
}

// A save whose second file cannot be written (a full disk) changes neither file: the persons and
// the annotations on disk are still the previous ones, and they still agree.
TEST(Persons, SaveOfPersonsAndAnnotationsIsAllOrNothing) {
  test::TempDir tmp;
  Dataset d = datasetIn(tmp.path());
  d.persons = {{"A", "", ""}, {"B", "", ""}};
  saveDatasetFile(d);
  const Annotations old = twoPeople();
  saveAnnotatedDataset(d, d.persons, old, tmp / kAnnotationsFileName);
  const Persons saved = d.persons;

  Annotations now = old;
  removePerson(d.persons, now, "B");
  addPerson(d.persons, {"C", "", ""});
  setJoint(now, 1, "camB", "C", 0, {1, 2, Visibility::Visible});
  failWriteAt(2);  // dataset.json is staged, annotations.json finds the disk full
  const std::string e = test::errorText([&] { saveAnnotatedDataset(d, saved, now, tmp / kAnnotationsFileName); });
  failWriteAt(0);
  EXPECT_NE(e.find((tmp / kAnnotationsFileName).string() + ": cannot write: No space left on device"), std::string::npos) << e;
  Dataset onDisk = datasetFromJson(readJsonFile(tmp / kDatasetFileName), "dataset.json");
  EXPECT_EQ(onDisk.persons, saved);
  EXPECT_EQ(loadAnnotations(tmp / kAnnotationsFileName).items, old.items);
  for (const auto& entry : fs::directory_iterator(tmp.path()))
    EXPECT_EQ(entry.path().filename().string().find(".mvreid-tmp-"), std::string::npos) << entry.path();

  // The whole save: exactly the new persons, and the annotations that refer to them.
  saveAnnotatedDataset(d, saved, now, tmp / kAnnotationsFileName);
  Dataset after = datasetFromJson(readJsonFile(tmp / kDatasetFileName), "dataset.json");
  after.rig = d.rig;
  EXPECT_EQ(after.persons, d.persons);
  const Annotations back = loadAnnotations(tmp / kAnnotationsFileName);
  EXPECT_EQ(back.items, now.items);
  EXPECT_NO_THROW(validateAnnotations(back, after, "annotations.json"));
  // An annotations file outside the dataset is not the dataset's.
  test::TempDir elsewhere;
  EXPECT_NE(test::errorText([&] { saveAnnotatedDataset(d, saved, now, elsewhere / kAnnotationsFileName); })
                .find("is not inside the dataset folder"),
            std::string::npos);
}

}  // namespace
}  // namespace mvreid
