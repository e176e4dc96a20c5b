#include "annotation/annotation_edit.hpp"

#include <gtest/gtest.h>

namespace mvreid {
namespace {

AnnotationDocument sample() {
  AnnotationDocument d;
  d.persons = {{"A", "", ""}, {"B", "", ""}};
  setJoint(d.annotations, 0, "cam1", "A", 0, {1, 2, Visibility::Visible});
  setJoint(d.annotations, 0, "cam2", "A", 3, {5, 6, Visibility::Occluded});
  setJoint(d.annotations, 1, "cam1", "B", 7, {8, 9, Visibility::Visible});
  return d;
}

bool same(const Annotations& a, const Annotations& b) {
  if (a.items.size() != b.items.size()) return false;
  for (const PersonAnnotation& item : a.items) {
    const PersonAnnotation* other = findAnnotation(b, item.frameset, item.camera, item.person);
    if (!other || !(*other == item)) return false;
  }
  return true;
}

TEST(AnnotationEdit, ViewChangeIsNulloptWhenNothingChanges) {
  const AnnotationDocument d = sample();
  PersonAnnotation same = *findAnnotation(d.annotations, 0, "cam1", "A");
  EXPECT_FALSE(viewChange(d.annotations, 0, "cam1", "A", same));
  // No labelled joint left is the same as no annotation.
  EXPECT_FALSE(viewChange(d.annotations, 4, "cam1", "A", PersonAnnotation{}));
  const auto removal = viewChange(d.annotations, 0, "cam1", "A", PersonAnnotation{});
  ASSERT_TRUE(removal);
  EXPECT_TRUE(removal->before);
  EXPECT_FALSE(removal->after);
  // The key is taken from the arguments, not from the value.
  PersonAnnotation moved = same;
  moved.frameset = 99;
  const auto change = viewChange(d.annotations, 2, "cam3", "B", moved);
  ASSERT_TRUE(change);
  EXPECT_EQ(change->after->frameset, 2);
  EXPECT_EQ(change->after->camera, "cam3");
  EXPECT_EQ(change->after->person, "B");
}

TEST(AnnotationEdit, ApplyAndRevertAreExactInverses) {
  AnnotationDocument d = sample();
  const AnnotationDocument original = d;
  AnnotationDocument target = d;
  // Rename A to B in cam2 of frame-set 0, remove B's view, add a person.
  setIdentity(target.annotations, 0, "cam2", "A", "B");
  removeAnnotation(target.annotations, 1, "cam1", "B");
  setJoint(target.annotations, 0, "cam1", "A", 13, {3, 3, Visibility::Visible});
  target.persons.push_back({"C", "Carl", ""});

  AnnotationEdit edit;
  edit.changes = viewChanges(d.annotations, target.annotations);
  edit.personsBefore = d.persons;
  edit.personsAfter = target.persons;
  EXPECT_EQ(edit.changes.size(), 4u);  // cam1/A changed, cam2/A gone, cam2/B new, 1/cam1/B gone
  EXPECT_FALSE(edit.empty());
  edit.apply(d);
  EXPECT_TRUE(same(d.annotations, target.annotations));
  EXPECT_EQ(d.persons, target.persons);
  edit.revert(d);
  EXPECT_TRUE(same(d.annotations, original.annotations));
  EXPECT_EQ(d.persons, original.persons);
  EXPECT_TRUE(viewChanges(d.annotations, original.annotations).empty());
  EXPECT_TRUE(AnnotationEdit{}.empty());
}

}  // namespace
}  // namespace mvreid
