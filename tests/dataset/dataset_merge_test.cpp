// Three-way merge of persons and annotations: edits of different people, views, names and joints
// are both kept; the same field changed differently, a person or view one side removed and the
// other changed, or an annotation of a person the other side removed, is a conflict named by its
// item and field (and the caller writes nothing).

#include "dataset/dataset_merge.hpp"

#include <gtest/gtest.h>

namespace mvreid {
namespace {

PersonAnnotation at(int frameset, const std::string& camera, const std::string& person, double x) {
  PersonAnnotation a;
  a.frameset = frameset;
  a.camera = camera;
  a.person = person;
  a.joints[0] = {x, 10, Visibility::Visible};
  return a;
}

AnnotatedDataset baseState() {
  AnnotatedDataset d;
  d.persons = {{"A", "", ""}, {"B", "", ""}};
  d.annotations.items = {at(0, "c1", "A", 1), at(0, "c1", "B", 2)};
  return d;
}

TEST(DatasetMerge, EditsOfDifferentPeopleAndViewsAreBothKept) {
  const AnnotatedDataset base = baseState();
  AnnotatedDataset mine = base, theirs = base;
  mine.annotations.items.push_back(at(1, "c1", "A", 3));  // the studio annotates
  mine.persons[1].name = "Bea";                            // and names B
  theirs.persons.push_back({"C", "", "red"});              // the CLI adds C
  theirs.annotations.items.push_back(at(0, "c2", "C", 4));
  theirs.annotations.items[0].joints[0].x = 1.5;  // and moves A's head in view (0, c1)
  const DatasetMerge m = mergeAnnotatedDatasets(base, mine, theirs);
  ASSERT_TRUE(m.ok()) << m.conflicts.front().item;
  EXPECT_EQ(m.merged.persons, (Persons{{"A", "", ""}, {"B", "Bea", ""}, {"C", "", "red"}}));
  EXPECT_EQ(m.merged.annotations.items,
            (std::vector<PersonAnnotation>{at(0, "c1", "A", 1.5), at(0, "c1", "B", 2), at(1, "c1", "A", 3),
                                           at(0, "c2", "C", 4)}));
  EXPECT_EQ(m.takenFromTheirs, 3);  // C, C's view, A's moved head
}

TEST(DatasetMerge, DifferentFieldsOfOnePersonAndJointsOfOneViewAreBothKept) {
  const AnnotatedDataset base = baseState();
  AnnotatedDataset mine = base, theirs = base;
  mine.persons[0].name = "Ann";
  theirs.persons[0].description = "red coat";
  mine.annotations.items[1].joints[0].x = 20;                        // B's head moved here
  theirs.annotations.items[1].joints[1] = {5, 6, Visibility::Occluded};  // B's neck placed there
  // Both place B in view (2, c3), at different joints: a new view merges joint by joint too.
  PersonAnnotation mineNew = at(2, "c3", "B", 7), theirsNew = at(2, "c3", "B", 7);
  theirsNew.joints[0] = {};
  theirsNew.joints[2] = {8, 9, Visibility::Visible};
  mine.annotations.items.push_back(mineNew);
  theirs.annotations.items.push_back(theirsNew);
  const DatasetMerge m = mergeAnnotatedDatasets(base, mine, theirs);
  ASSERT_TRUE(m.ok()) << m.conflicts.front().item << " " << m.conflicts.front().field;
  EXPECT_EQ(m.merged.persons, (Persons{{"A", "Ann", "red coat"}, {"B", "", ""}}));
  PersonAnnotation b = at(0, "c1", "B", 20);
  b.joints[1] = {5, 6, Visibility::Occluded};
  PersonAnnotation bNew = at(2, "c3", "B", 7);
  bNew.joints[2] = {8, 9, Visibility::Visible};
  EXPECT_EQ(m.merged.annotations.items, (std::vector<PersonAnnotation>{at(0, "c1", "A", 1), b, bNew}));
}

TEST(DatasetMerge, TheSameFieldChangedDifferentlyIsAConflict) {
  const AnnotatedDataset base = baseState();
  AnnotatedDataset mine = base, theirs = base;
  mine.annotations.items[1].joints[0].x = 20;
  theirs.annotations.items[1].joints[0].x = 30;
  mine.persons[0].name = "Ann";
  theirs.persons[0].name = "Anna";
  mine.persons.push_back({"C", "Carl", ""});  // both add the next free id: two people, one id
  theirs.persons.push_back({"C", "Cleo", ""});
  const DatasetMerge m = mergeAnnotatedDatasets(base, mine, theirs);
  EXPECT_EQ(m.conflicts, (std::vector<MergeConflict>{
                             {"person \"A\"", "name", "changed here and by another process"},
                             {"person \"C\"", "name", "added here and by another process"},
                             {"frame-set 0, camera \"c1\", person \"B\"", "joints.head", "changed here and by another process"}}));
  // The same change on both sides is no conflict.
  theirs = mine;
  EXPECT_TRUE(mergeAnnotatedDatasets(base, mine, theirs).ok());
}

TEST(DatasetMerge, APersonOrViewRemovedOnOneSideAndChangedOnTheOtherIsAConflict) {
  const AnnotatedDataset base = baseState();
  AnnotatedDataset mine = base, theirs = base;
  mine.persons[1].description = "hat";                   // the studio describes B
  theirs.persons.pop_back();                             // the CLI removed B with its views
  theirs.annotations.items.pop_back();
  mine.annotations.items.erase(mine.annotations.items.begin());  // the studio deletes A's view
  theirs.annotations.items[0].joints[0].y = 11;                  // the CLI's import moved it
  const DatasetMerge m = mergeAnnotatedDatasets(base, mine, theirs);
  EXPECT_EQ(m.conflicts, (std::vector<MergeConflict>{
                             {"person \"B\"", "description", "changed here, removed by another process"},
                             {"frame-set 0, camera \"c1\", person \"A\"", "joints.head", "removed here, changed by another process"}}));
}

TEST(DatasetMerge, AnAnnotationOfAPersonTheOtherSideRemovedIsAConflict) {
  const AnnotatedDataset base = baseState();
  AnnotatedDataset mine = base, theirs = base;
  mine.annotations.items.push_back(at(1, "c2", "B", 5));  // the studio annotates B
  theirs.persons.pop_back();                              // the CLI removed B with its views
  theirs.annotations.items.pop_back();
  const DatasetMerge m = mergeAnnotatedDatasets(base, mine, theirs);
  EXPECT_EQ(m.conflicts, (std::vector<MergeConflict>{{"frame-set 1, camera \"c2\", person \"B\"", "person",
                                                      "names a person the other edit removed or renamed"}}));
}

}  // namespace
}  // namespace mvreid
