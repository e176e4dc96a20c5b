#include "annotation/annotation_progress.hpp"

#include <gtest/gtest.h>

#include "annotation/annotation_fixture.hpp"

namespace mvreid {
namespace {

TEST(AnnotationProgress, CountsViewsPersonsAndJoints) {
  const Dataset d = test::annotationDataset();
  Annotations a;
  // Frame-set 10: A complete in all four views; B with 3 joints in one view.
  for (const std::string& cam : d.cameras)
    for (int j = 0; j < kJointCount; ++j) setJoint(a, 10, cam, "A", j, {1, 1, j % 3 ? Visibility::Visible : Visibility::Occluded});
  for (int j = 0; j < 3; ++j) setJoint(a, 10, d.cameras[1], "B", j, {2, 2, Visibility::Visible});
  // Frame-set 11: A complete everywhere. An unknown camera is not counted.
  for (const std::string& cam : d.cameras)
    for (int j = 0; j < kJointCount; ++j) setJoint(a, 11, cam, "A", j, {1, 1, Visibility::Visible});
  setJoint(a, 11, "elsewhere", "A", 0, {1, 1, Visibility::Visible});

  const auto all = annotationProgress(d, a);
  ASSERT_EQ(all.size(), 3u);
  const FrameSetProgress& p = all.at(10);
  EXPECT_EQ(p.views, 4);
  EXPECT_EQ(p.annotatedViews, 4);
  EXPECT_EQ(p.persons, 2);
  EXPECT_EQ(p.joints, 4 * kJointCount + 3);
  EXPECT_EQ(p.expectedJoints, 2 * 4 * kJointCount);
  EXPECT_FALSE(p.complete());
  EXPECT_TRUE(all.at(11).complete());
  EXPECT_EQ(all.at(11).joints, 4 * kJointCount);
  EXPECT_FALSE(all.at(12).complete());  // nobody annotated
  EXPECT_EQ(all.at(12).persons, 0);
  const FrameSetProgress one = frameSetProgress(d, a, 10);
  EXPECT_EQ(one.joints, p.joints);
  EXPECT_EQ(one.expectedJoints, p.expectedJoints);
}

}  // namespace
}  // namespace mvreid
