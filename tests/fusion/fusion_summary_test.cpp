// The summary a fusion run gives without ground truth, on people built with known statures
// above a known floor (z = 0 in the synthetic rig's world).

#include "fusion/fusion_summary.hpp"

#include <gtest/gtest.h>

#include "fusion/synthetic_rig.hpp"

namespace mvreid {
namespace {

FusedPersonRecord personAt(int index, const Skeleton3D& skeleton, double errorPx, int views = 3) {
  FusedPersonRecord r;
  r.person = index;
  r.pose.skeleton = skeleton;
  PerJoint<double> e;
  e.fill(errorPx);
  r.pose.errorPx.assign(views, e);
  r.pose.viewUsed.assign(views, true);
  return r;
}

TEST(FusionSummary, StaturesFloorImplausiblePeopleAndReprojectionErrors) {
  FusionResults results;
  // Three people of stature 1.62 m (head at 1.70, ankles at 0.08 above z = 0) per frame-set and
  // one floating 1 m above the floor in frame-set 1.
  std::vector<FrameSetFusionRecord> framesets;
  for (int f = 0; f < 2; ++f) {
    FrameSetFusionRecord record;
    record.frameset = f;
    for (int p = 0; p < 3; ++p)
      record.people.push_back(personAt(p, test::standingPerson(Eigen::Vector3d(p, f, 0)), 2.0 + p));
    results.framesets.push_back(record);
  }
  results.framesets[1].people.push_back(personAt(3, test::standingPerson(Eigen::Vector3d(5, 5, 1.0)), 10.0));
  results.floor = estimateFloorPlane(results.skeletons(), Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(results.floor);

  const FusionResultsSummary s = summarizeFusionResults(results);
  EXPECT_EQ(s.framesets, 2);
  EXPECT_EQ(s.people, 7);
  ASSERT_TRUE(s.stature);
  EXPECT_NEAR(s.stature->min, 1.62, 1e-9);
  EXPECT_NEAR(s.stature->median, 1.62, 1e-9);
  ASSERT_EQ(s.implausible.size(), 1u);
  EXPECT_EQ(s.implausible[0], (FusedPersonId{1, 3}));
  ASSERT_EQ(s.perFrameSet.size(), 2u);
  EXPECT_EQ(s.perFrameSet[0].people, 3);
  EXPECT_EQ(s.perFrameSet[0].implausible, 0);
  EXPECT_DOUBLE_EQ(s.perFrameSet[0].reprojectionErrorPx, 3.0);  // (2 + 3 + 4) / 3
  EXPECT_EQ(s.perFrameSet[1].implausible, 1);
  EXPECT_DOUBLE_EQ(s.perFrameSet[1].reprojectionErrorPx, 4.75);  // (2 + 3 + 4 + 10) / 4
  EXPECT_DOUBLE_EQ(s.reprojectionErrorPx, (9.0 + 19.0) / 7);

  const Json j = floorSummaryToJson(s);
  EXPECT_EQ(j["implausible_people"].size(), 1u);
  EXPECT_EQ(j["implausible_people"][0]["person"], 3);
  EXPECT_NEAR(j["stature_m"]["median"].get<double>(), 1.62, 1e-9);
}

TEST(FusionSummary, AnUnfinishedRunGetsTheFloorUnderItsPeopleSoFar) {
  FusionResults results;  // no floor: the run was cancelled
  FrameSetFusionRecord record;
  for (int p = 0; p < 3; ++p) record.people.push_back(personAt(p, test::standingPerson(Eigen::Vector3d(p, 0, 0)), 1.0));
  results.framesets.push_back(record);
  const FusionResultsSummary s = summarizeFusionResults(results);
  ASSERT_TRUE(s.floor);
  EXPECT_NEAR(s.floor->height(Eigen::Vector3d(0, 0, 0.08)), 0.0, 0.02);
  EXPECT_TRUE(s.implausible.empty());
  EXPECT_TRUE(floorSummaryToJson(summarizeFusionResults(FusionResults{})).is_null());
}

}  // namespace
}  // namespace mvreid
