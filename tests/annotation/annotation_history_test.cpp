#include "annotation/annotation_history.hpp"

#include <gtest/gtest.h>

namespace mvreid {
namespace {

AnnotationEdit placing(const Annotations& a, int joint, double x) {
  PersonAnnotation after;
  if (const PersonAnnotation* p = findAnnotation(a, 0, "cam1", "A")) after = *p;
  after.joints[static_cast<std::size_t>(joint)] = {x, 1.0, Visibility::Visible};
  AnnotationEdit e;
  e.joint = joint;
  e.changes.push_back(*viewChange(a, 0, "cam1", "A", after));
  return e;
}

double xOf(const AnnotationDocument& d, int joint) {
  const PersonAnnotation* p = findAnnotation(d.annotations, 0, "cam1", "A");
  return p && p->joints[static_cast<std::size_t>(joint)].labelled() ? p->joints[static_cast<std::size_t>(joint)].x : -1;
}

TEST(AnnotationHistory, UndoRedoAndANewEditDropsTheUndoneOnes) {
  AnnotationDocument d;
  AnnotationHistory h;
  const auto r0 = h.revision();
  h.push(placing(d.annotations, 0, 10), d);
  h.push(placing(d.annotations, 1, 20), d);
  h.push(placing(d.annotations, 0, 30), d);
  EXPECT_EQ(h.size(), 3u);
  EXPECT_EQ(xOf(d, 0), 30);
  EXPECT_NE(h.revision(), r0);

  ASSERT_EQ(h.undo(d)->joint, 0);
  EXPECT_EQ(xOf(d, 0), 10);
  ASSERT_EQ(h.undo(d)->joint, 1);
  EXPECT_EQ(xOf(d, 1), -1);
  EXPECT_EQ(h.position(), 1u);
  EXPECT_TRUE(h.canRedo());
  ASSERT_TRUE(h.redo(d));
  EXPECT_EQ(xOf(d, 1), 20);
  // A new edit after an undo: the undone one is gone for good.
  h.undo(d);
  h.push(placing(d.annotations, 5, 50), d);
  EXPECT_EQ(h.size(), 2u);
  EXPECT_FALSE(h.canRedo());
  EXPECT_FALSE(h.redo(d));
  h.undo(d);
  h.undo(d);
  EXPECT_FALSE(h.undo(d));
  EXPECT_TRUE(d.annotations.items.empty());
  // Empty edits are not recorded.
  const auto before = h.revision();
  h.push(AnnotationEdit{}, d);
  EXPECT_EQ(h.size(), 2u);
  EXPECT_EQ(h.revision(), before);
}

}  // namespace
}  // namespace mvreid
