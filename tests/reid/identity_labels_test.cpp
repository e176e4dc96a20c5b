// Identity labels located in 3D from their annotated joints.

#include "reid/identity_labels.hpp"

#include <gtest/gtest.h>

#include "geometry/projection.hpp"
#include "geometry/rig_fixture.hpp"

namespace mvreid {
namespace {

Skeleton3D personAt(double x, double y) {
  Skeleton3D s;
  for (int j = 0; j < kJointCount; ++j) {
    s.joints[static_cast<std::size_t>(j)] = Eigen::Vector3d(x + 0.02 * j, y - 0.01 * j, 1.8 - 0.12 * j);
    s.valid[static_cast<std::size_t>(j)] = true;
  }
  return s;
}

// Head and neck of `s` marked in the given cameras (as the Panoptic labels are).
void label(Annotations& a, const Rig& rig, int frameset, const std::string& person, const Skeleton3D& s,
           const std::vector<int>& cameras, Visibility visibility = Visibility::Visible) {
  for (int c : cameras) {
    PersonAnnotation item;
    item.frameset = frameset;
    item.camera = rig.cameras[static_cast<std::size_t>(c)].id;
    item.person = person;
    for (int j : {0, 1}) {
      const Eigen::Vector2d p = *projectPoint(rig.cameras[static_cast<std::size_t>(c)], s.joints[static_cast<std::size_t>(j)]);
      item.joints[static_cast<std::size_t>(j)] = {p.x(), p.y(), visibility};
    }
    a.items.push_back(item);
  }
}

TEST(IdentityLabels, LocatesLabelledJointsSeenInTwoViews) {
  const Rig rig = test::circleRig(4);
  Annotations a;
  label(a, rig, 3, "anna", personAt(0.2, 0.1), {0, 2});
  label(a, rig, 3, "bruno", personAt(-0.6, 0.4), {1}, Visibility::Occluded);
  label(a, rig, 3, "bruno", personAt(-0.6, 0.4), {3});
  const auto located = locateAnnotatedPeople(a, rig);
  ASSERT_EQ(located.size(), 2u);
  EXPECT_EQ(located[0].person, "anna");
  EXPECT_EQ(located[0].views, 2);
  ASSERT_TRUE(located[0].joints[0] && located[0].joints[1]);
  EXPECT_LT((*located[0].joints[0] - personAt(0.2, 0.1).joints[0]).norm(), 1e-6);
  EXPECT_FALSE(located[0].joints[5]);  // never labelled
  // Occluded marks count: their position was marked.
  ASSERT_TRUE(located[1].located());
  EXPECT_LT((*located[1].joints[1] - personAt(-0.6, 0.4).joints[1]).norm(), 1e-6);
  // One view only: not located.
  Annotations one;
  label(one, rig, 0, "carla", personAt(0, 0), {1});
  EXPECT_FALSE(locateAnnotatedPeople(one, rig).front().located());
}

}  // namespace
}  // namespace mvreid
