// Which annotated person a fused person is: by the distance of its reprojections to the
// annotations (nearest first, one to one, within the maximum), else the person its detections
// came from where that person is not annotated. People are laid out in pixels, so every distance
// is known in closed form.

#include "fusion/fused_person_identity.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "support/figure_layout.hpp"

namespace mvreid {
namespace {

const std::vector<std::string> kCameras = {"cam0", "cam1"};

using test::standingFigure;

Skeleton2D shifted(Skeleton2D s, double dx, double dy) {
  for (auto& j : s.joints) j += Eigen::Vector2d(dx, dy);
  return s;
}

// A fused person seen in both views at these positions.
FusedPersonRecord fused(int index, const Skeleton2D& view0, const Skeleton2D& view1, const std::string& source = {}) {
  FusedPersonRecord p;
  p.person = index;
  p.pose.reprojected = {view0, view1};
  p.sourcePerson = {source, source};
  return p;
}

void annotate(Annotations& a, int frameset, const std::string& camera, const std::string& person, const Skeleton2D& s) {
  a.items.push_back(test::annotationOf(frameset, camera, person, s));
}

TEST(FusedPersonIdentity, DistanceIsTheMeanOverTheJointsAndViewsBothHave) {
  const Skeleton2D anna = standingFigure(100, 50);
  Annotations a;
  annotate(a, 0, "cam0", "anna", anna);
  Skeleton2D onlyHead = standingFigure(400, 60);
  for (std::size_t j = 1; j < static_cast<std::size_t>(kJointCount); ++j) onlyHead.valid[j] = false;
  annotate(a, 0, "cam1", "anna", onlyHead);
  // 3 px off in the first view (14 joints), 4 px right and 3 down in the second (its one joint).
  const FusedPersonRecord p = fused(0, shifted(anna, 3, 0), shifted(standingFigure(400, 60), 4, 3));
  const std::vector<const PersonAnnotation*> annotations = {&a.items[0], &a.items[1]};
  EXPECT_NEAR(annotationDistancePx(p, kCameras, annotations), (14 * 3.0 + 5.0) / 15.0, 1e-12);
  // A view the results do not have, or no shared joint: not compared.
  EXPECT_NEAR(annotationDistancePx(p, {"cam0", "other"}, annotations), 3.0, 1e-12);
  EXPECT_TRUE(std::isinf(annotationDistancePx(p, {"x", "y"}, annotations)));
}

TEST(FusedPersonIdentity, NearestFirstOnePersonEachWithinTheMaximum) {
  Annotations a;
  for (const auto& camera : kCameras) {
    annotate(a, 2, camera, "anna", standingFigure(100, 50));
    annotate(a, 2, camera, "bruno", standingFigure(300, 50));
    annotate(a, 5, camera, "carla", standingFigure(500, 50));  // another frame-set
  }
  FrameSetFusionRecord record;
  record.frameset = 2;
  // Bruno 10 px off; anna 20 px off (a duplicate) and anna 2 px off; a stranger; carla's place.
  record.people = {fused(0, shifted(standingFigure(300, 50), 10, 0), shifted(standingFigure(300, 50), 0, 10)),
                   fused(1, shifted(standingFigure(100, 50), 20, 0), shifted(standingFigure(100, 50), 20, 0)),
                   fused(2, shifted(standingFigure(100, 50), 0, 2), shifted(standingFigure(100, 50), 0, 2)),
                   fused(3, standingFigure(900, 50), standingFigure(900, 50)), fused(4, standingFigure(500, 50), standingFigure(500, 50))};
  const auto identified = identifyFusedPeople(record, kCameras, &a);
  ASSERT_EQ(identified.size(), 2u);
  EXPECT_EQ(identified[0].fused, 2u);
  EXPECT_EQ(identified[0].person, "anna");
  EXPECT_NEAR(identified[0].distancePx, 2.0, 1e-12);
  EXPECT_EQ(identified[1].fused, 0u);
  EXPECT_EQ(identified[1].person, "bruno");
  EXPECT_NEAR(identified[1].distancePx, 10.0, 1e-12);
  EXPECT_EQ(fusedPersonIdentities(record, kCameras, &a), (std::vector<std::string>{"bruno", "", "anna", "", ""}));
  // Nearer than 5 px of their 260 px only: bruno is nobody.
  FusedIdentityOptions strict;
  strict.maxDistance = 5.0 / 260.0;
  EXPECT_EQ(fusedPersonIdentities(record, kCameras, &a, strict), (std::vector<std::string>{"", "", "anna", "", ""}));
}

// The bound is half the fused person's size in the views compared, so the rule reads the same at
// any resolution: the figure is 260 px tall, and 4 times larger in a 4 times larger image.
TEST(FusedPersonIdentity, WithinHalfThePersonsSizeAtAnyScale) {
  for (const double scale : {1.0, 4.0}) {
    const auto scaled = [scale](const Skeleton2D& s) {
      Skeleton2D out = s;
      for (auto& j : out.joints) j *= scale;
      return out;
    };
    Annotations a;
    for (const auto& camera : kCameras) annotate(a, 0, camera, "anna", scaled(standingFigure(100, 50)));
    FrameSetFusionRecord record;
    record.people = {fused(0, scaled(shifted(standingFigure(100, 50), 0.45 * 260, 0)), scaled(shifted(standingFigure(100, 50), 0.45 * 260, 0)))};
    EXPECT_EQ(fusedPersonIdentities(record, kCameras, &a), std::vector<std::string>{"anna"}) << scale;
    record.people = {fused(0, scaled(shifted(standingFigure(100, 50), 0.55 * 260, 0)), scaled(shifted(standingFigure(100, 50), 0.55 * 260, 0)))};
    EXPECT_EQ(fusedPersonIdentities(record, kCameras, &a), std::vector<std::string>{""}) << scale;
  }
}

// A figure 260 px tall whose left joints are 100 px to one side of its head and its right ones
// 100 px to the other.
Skeleton2D wideFigure(double x, double y) {
  Skeleton2D s = standingFigure(x, y);
  for (int j = 0; j < kJointCount; ++j)
    if (mirroredJoint(j) != j) s.joints[static_cast<std::size_t>(j)].x() = x + (mirroredJoint(j) > j ? -100.0 : 100.0);
  return s;
}

// A skeleton whose left and right are exchanged as a whole (it faces backwards) is still its
// person: each left/right pair is compared in its nearer pairing. Joint for joint it is 200 px
// off on 12 of its 14 joints, beyond half its size, where the plain distance lost it.
TEST(FusedPersonIdentity, AMirroredSkeletonIsStillItsPerson) {
  Annotations a;
  for (const auto& camera : kCameras) {
    annotate(a, 0, camera, "anna", wideFigure(300, 50));
    annotate(a, 0, camera, "bruno", wideFigure(900, 50));
  }
  const Skeleton2D backwards = wideFigure(300, 50).mirrored();
  double plain = 0.0;
  for (int j = 0; j < kJointCount; ++j)
    plain += (backwards.joints[static_cast<std::size_t>(j)] - wideFigure(300, 50).joints[static_cast<std::size_t>(j)]).norm();
  ASSERT_GT(plain / kJointCount, 0.5 * 260.0);
  FrameSetFusionRecord record;
  record.people = {fused(0, shifted(wideFigure(900, 50), 4, 0), shifted(wideFigure(900, 50), 4, 0)),
                   fused(1, shifted(backwards, 0, 3), shifted(backwards, 0, 3))};
  const auto identified = identifyFusedPeople(record, kCameras, &a);
  ASSERT_EQ(identified.size(), 2u);
  EXPECT_EQ(identified[0].person, "anna");
  EXPECT_NEAR(identified[0].distancePx, 3.0, 1e-12);
  EXPECT_EQ(identified[1].person, "bruno");
  EXPECT_NEAR(identified[1].distancePx, 4.0, 1e-12);
}

TEST(FusedPersonIdentity, RecordedSourceWhereNoAnnotationSaysWho) {
  Annotations a;
  for (const auto& camera : kCameras) annotate(a, 0, camera, "anna", standingFigure(100, 50));
  FrameSetFusionRecord record;
  // Fused from anna's detections but far from her annotations: the annotations decide (nobody).
  // From dario's (not annotated here): dario, once; the majority of the views counts.
  FusedPersonRecord mixed = fused(2, standingFigure(700, 50), standingFigure(700, 50));
  mixed.sourcePerson = {"elena", "dario"};
  mixed.pose.reprojected.push_back(standingFigure(700, 50));
  mixed.sourcePerson.push_back("dario");
  record.people = {fused(0, standingFigure(500, 50), standingFigure(500, 50), "anna"), fused(1, standingFigure(600, 50), standingFigure(600, 50), "dario"),
                   mixed, fused(3, shifted(standingFigure(100, 50), 1, 1), standingFigure(100, 50), "bruno")};
  EXPECT_EQ(fusedPersonIdentities(record, kCameras, &a), (std::vector<std::string>{"", "dario", "", "anna"}));
  // Without annotations the record alone.
  EXPECT_EQ(fusedPersonIdentities(record, kCameras, nullptr), (std::vector<std::string>{"anna", "dario", "", "bruno"}));
}

}  // namespace
}  // namespace mvreid
