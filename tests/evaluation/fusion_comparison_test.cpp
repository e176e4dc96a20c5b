// Two fusion runs compared per frame-set against closed-form values: runs built by hand whose
// 3D people differ by a known offset and whose reprojections sit a known distance from the
// annotations, so pairing distances, pose errors (eq. 4.1) and their change are exact.

#include "evaluation/fusion_comparison.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "fusion/synthetic_rig.hpp"

namespace mvreid {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Every joint of `s` moved by (dx, dy).
Skeleton2D shifted(const Skeleton2D& s, double dx, double dy) {
  Skeleton2D out = s;
  for (auto& q : out.joints) q += Eigen::Vector2d(dx, dy);
  return out;
}

// One person per frame-set in every view of `rig`: 3D skeleton `person` moved by `offset`,
// reprojected = the true projection moved by `shift`, best detection moved by `best`, a
// reprojection error of `errorPx` per joint in every view.
FusedPersonRecord record(const Rig& rig, const Skeleton3D& person, const Eigen::Vector3d& offset, Eigen::Vector2d shift,
                         Eigen::Vector2d best, double errorPx) {
  FusedPersonRecord r;
  r.pose.method = FusionMethod::MinimumReprojectionError;
  r.pose.skeleton = person;
  for (auto& X : r.pose.skeleton.joints) X += offset;
  for (const Camera& cam : rig.cameras) {
    const Skeleton2D truth = test::projectSkeleton(cam, person);
    r.pose.observed.push_back(truth);
    r.pose.reprojected.push_back(shifted(truth, shift.x(), shift.y()));
    PerJoint<double> e;
    e.fill(errorPx);
    r.pose.errorPx.push_back(e);
    r.pose.viewErrorPx.push_back(errorPx * kJointCount);
    r.pose.viewUsed.push_back(true);
    r.pose.chosen.push_back({});
    r.bestDetection.push_back(shifted(truth, best.x(), best.y()));
    r.sourcePerson.push_back("");
  }
  return r;
}

FusionResults run(const Rig& rig, FusionMethod method, const std::vector<FrameSetFusionRecord>& framesets) {
  FusionResults r;
  r.detector = "simulated";
  r.options.method = method;
  r.cameras = rig.ids();
  r.framesets = framesets;
  r.complete = true;
  return r;
}

Annotations annotate(const Rig& rig, const Skeleton3D& person, const std::vector<int>& framesets) {
  Annotations a;
  for (int fs : framesets)
    for (const Camera& cam : rig.cameras) {
      PersonAnnotation p;
      p.frameset = fs;
      p.camera = cam.id;
      p.person = "p1";
      const Skeleton2D s = test::projectSkeleton(cam, person);
      for (int j = 0; j < kJointCount; ++j) p.joints[j] = {s.joints[j].x(), s.joints[j].y(), Visibility::Visible};
      a.items.push_back(p);
    }
  return a;
}

TEST(FusionComparison, PairsPeopleAndMeasuresPoseErrorsPerFrameSet) {
  const Rig rig = test::circleRig(3);
  const Skeleton3D person = test::standingPerson();
  const Eigen::Vector3d none(0, 0, 0);
  // Run A: reprojections (3, 4) px off the annotations (eq. 4.1 = 14 * 5), best detections 1 px
  // off; run B: (6, 8) px off in frame-set 0 and 0.1 m away in 3D; frame-set 1 only in A.
  FrameSetFusionRecord a0{0, 0.0, {record(rig, person, none, {3, 4}, {0, 1}, 2.0)}};
  FrameSetFusionRecord a1{1, 0.5, {record(rig, person, none, {3, 4}, {0, 1}, 4.0)}};
  FrameSetFusionRecord b0{0, 0.0, {record(rig, person, Eigen::Vector3d(0.1, 0, 0), {6, 8}, {0, 2}, 6.0)}};
  const FusionResults first = run(rig, FusionMethod::BestDetections, {a0, a1});
  const FusionResults second = run(rig, FusionMethod::MinimumReprojectionError, {b0});
  const Annotations truth = annotate(rig, person, {0, 1});

  const FusionComparison c = compareFusionResults(first, second, &truth);
  EXPECT_EQ(c.names[0], "best");
  EXPECT_EQ(c.names[1], "mre");
  ASSERT_EQ(c.framesets.size(), 2u);
  const FrameSetComparison& f0 = c.framesets[0];
  EXPECT_EQ(f0.frameset, 0);
  ASSERT_TRUE(f0.run[0] && f0.run[1]);
  EXPECT_EQ(f0.run[0]->people, 1);
  EXPECT_DOUBLE_EQ(f0.run[0]->reprojectionErrorPx, 2.0);
  EXPECT_DOUBLE_EQ(f0.run[1]->reprojectionErrorPx, 6.0);
  EXPECT_EQ(f0.paired, 1);
  ASSERT_TRUE(f0.pairDistanceMetres);
  EXPECT_NEAR(*f0.pairDistanceMetres, 0.1, 1e-12);
  ASSERT_TRUE(f0.poseErrorPx[0] && f0.poseErrorPx[1] && f0.singleCameraPx);
  EXPECT_NEAR(*f0.poseErrorPx[0], kJointCount * 5.0, 1e-9);
  EXPECT_NEAR(*f0.poseErrorPx[1], kJointCount * 10.0, 1e-9);
  EXPECT_NEAR(*f0.singleCameraPx, kJointCount * 1.0, 1e-9);
  EXPECT_NEAR(*f0.poseErrorChangePx(), kJointCount * 5.0, 1e-9);

  const FrameSetComparison& f1 = c.framesets[1];
  EXPECT_EQ(f1.frameset, 1);
  EXPECT_TRUE(f1.run[0]);
  EXPECT_FALSE(f1.run[1]);
  EXPECT_EQ(f1.paired, 0);
  EXPECT_FALSE(f1.pairDistanceMetres);
  EXPECT_FALSE(f1.poseErrorChangePx());
  EXPECT_DOUBLE_EQ(c.summaries[0].reprojectionErrorPx, 3.0);

  // Per picture: one picture per view and frame-set; B only has frame-set 0.
  ASSERT_TRUE(c.report);
  EXPECT_EQ(c.report->pictures.size(), 6u);
  const std::vector<double>* sb = perPictureSeries(*c.report, "mre");
  ASSERT_NE(sb, nullptr);
  int finite = 0;
  for (double v : *sb) finite += std::isfinite(v);
  EXPECT_EQ(finite, 3);

  const std::string csv = fusionComparisonCsv(c);
  EXPECT_NE(csv.find("frameset,best people,best reprojection_px,best implausible,mre people"), std::string::npos);
  EXPECT_NE(csv.find("\n0,1,2.0000,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",70.0000,140.0000,70.0000\n"), std::string::npos) << csv;
}

TEST(FusionComparison, WithoutAnnotationsNoPoseErrorsAndSameMethodsStaySeparate) {
  const Rig rig = test::circleRig(3);
  const Skeleton3D person = test::standingPerson();
  // Two people far apart in A, one of them in B: one pair, at distance 0.
  FrameSetFusionRecord a{0, 0.0,
                         {record(rig, person, Eigen::Vector3d::Zero(), {0, 0}, {0, 0}, 1.0),
                          record(rig, person, Eigen::Vector3d(3, 0, 0), {0, 0}, {0, 0}, 1.0)}};
  FrameSetFusionRecord b{0, 0.0, {record(rig, person, Eigen::Vector3d(3, 0, 0), {0, 0}, {0, 0}, 1.0)}};
  const FusionResults first = run(rig, FusionMethod::MinimumReprojectionError, {a});
  const FusionResults second = run(rig, FusionMethod::MinimumReprojectionError, {b});
  const FusionComparison c = compareFusionResults(first, second, nullptr);
  EXPECT_EQ(c.names[0], "mre");
  EXPECT_EQ(c.names[1], "mre (2)");
  EXPECT_FALSE(c.report);
  ASSERT_EQ(c.framesets.size(), 1u);
  EXPECT_EQ(c.framesets[0].paired, 1);
  EXPECT_NEAR(*c.framesets[0].pairDistanceMetres, 0.0, 1e-12);
  EXPECT_FALSE(c.framesets[0].poseErrorPx[0]);
  EXPECT_EQ(fusionComparisonCsv(c).find("pose_error"), std::string::npos);
  // The same method fused again on its floor is its own series, named so.
  FusionResults onFloor = second;
  onFloor.floorPass = true;
  const FusionComparison floors = compareFusionResults(first, onFloor, nullptr);
  EXPECT_EQ(floors.names[0], "mre");
  EXPECT_EQ(floors.names[1], "mre+floor");
}

TEST(FusionComparison, MeanJointDistanceUsesCommonJointsOnly) {
  Skeleton3D a = test::standingPerson(), b = test::standingPerson();
  b.joints[0] += Eigen::Vector3d(0, 0, 1.4);  // only joint 0 moves, 1.4 m
  EXPECT_NEAR(*meanJointDistance(a, b), 1.4 / kJointCount, 1e-12);
  b.valid.fill(false);
  EXPECT_FALSE(meanJointDistance(a, b));
  (void)kNaN;
}

TEST(FusionComparison, MedianJointDistanceIgnoresAFewWrongJoints) {
  Skeleton3D a = test::standingPerson(), b = test::standingPerson();
  // Every joint 0.1 m off along x, three of them (a wrong arm) 1 m more: the median stays 0.1.
  for (auto& X : b.joints) X += Eigen::Vector3d(0.1, 0, 0);
  for (int j : {3, 4, 6}) b.joints[j] += Eigen::Vector3d(1.0, 0, 0);
  EXPECT_NEAR(*medianJointDistance(a, b), 0.1, 1e-12);
  // An even count: the mean of the middle two (7 joints at 0.1 m, 7 at 1.1 m).
  for (int j : {7, 8, 9, 10}) b.joints[j] += Eigen::Vector3d(1.0, 0, 0);
  EXPECT_NEAR(*medianJointDistance(a, b), 0.6, 1e-12);
  b.valid.fill(false);
  EXPECT_FALSE(medianJointDistance(a, b));
}

TEST(FusionComparison, AgainstAReferenceEachReferencePersonOnceAndNobodyElse) {
  const Rig rig = test::circleRig(3);
  const Skeleton3D person = test::standingPerson();
  const Eigen::Vector3d o = Eigen::Vector3d::Zero(), far(3, 0, 0);
  auto at = [&](const Eigen::Vector3d& offset) { return record(rig, person, offset, {0, 0}, {0, 0}, 1.0); };
  // Reference: one person in frame-sets 0-3, two in 4 (the second 3 m away).
  std::vector<FrameSetFusionRecord> ref;
  for (int f = 0; f < 4; ++f) ref.push_back({f, 0.0, {at(o)}});
  ref.push_back({4, 0.0, {at(o), at(far)}});
  // The run: 0 right (0.1 m off), 1 too far (0.2 m), 2 right plus somebody 3 m away, 3 missing
  // from the run, 4 one of the two (a person in the middle of neither matches).
  std::vector<FrameSetFusionRecord> mine = {{0, 0.0, {at({0.1, 0, 0})}},
                                            {1, 0.0, {at({0, 0.2, 0})}},
                                            {2, 0.0, {at(far), at({0, 0, 0.05})}},
                                            {4, 0.0, {at({1.5, 0, 0}), at(far + Eigen::Vector3d(0, 0.14, 0))}}};
  const ReferenceComparison c =
      compareWithReference(run(rig, FusionMethod::MinimumReprojectionError, mine), run(rig, FusionMethod::MinimumReprojectionError, ref));
  ASSERT_EQ(c.framesets.size(), 5u);
  const auto& f0 = c.framesets[0];
  EXPECT_EQ(f0.matched, 1);
  EXPECT_NEAR(*f0.nearestMetres[0], 0.1, 1e-12);
  EXPECT_TRUE(f0.right());
  EXPECT_FALSE(c.framesets[1].right());
  EXPECT_EQ(c.framesets[1].matched, 0);
  EXPECT_NEAR(*c.framesets[1].nearestMetres[0], 0.2, 1e-12);
  EXPECT_EQ(c.framesets[2].matched, 1);
  EXPECT_EQ(c.framesets[2].others(), 1);
  EXPECT_NEAR(*c.framesets[2].nearestMetres[0], 0.05, 1e-12);
  EXPECT_FALSE(c.framesets[2].right());
  EXPECT_EQ(c.framesets[3].people, 0);
  EXPECT_FALSE(c.framesets[3].nearestMetres[0]);
  EXPECT_FALSE(c.framesets[3].right());
  // 0.14 m is within the default 0.15 m.
  EXPECT_EQ(c.framesets[4].matched, 1);
  EXPECT_NEAR(*c.framesets[4].nearestMetres[1], 0.14, 1e-12);
  EXPECT_NEAR(*c.framesets[4].nearestMetres[0], 1.5, 1e-12);
  EXPECT_FALSE(c.framesets[4].right());
  EXPECT_EQ(c.right(), 1);
  const std::string csv = referenceComparisonCsv(c);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "frameset,people,reference_people,matched,others,right,nearest_m");
  EXPECT_NE(csv.find("\n0,1,1,1,0,1,0.1000\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n4,2,2,1,1,0,1.5000;0.1400\n"), std::string::npos) << csv;
}

TEST(FusionComparison, FrameSetMeansSkipMissingPictures) {
  PoseEvaluationReport r;
  r.pictures = {{0, "c1", "p"}, {0, "c2", "p"}, {1, "c1", "p"}, {2, "c1", "p"}};
  const auto means = frameSetMeans(r, {10.0, 20.0, kNaN, 4.0});
  ASSERT_EQ(means.size(), 2u);
  EXPECT_DOUBLE_EQ(means.at(0), 15.0);
  EXPECT_DOUBLE_EQ(means.at(2), 4.0);
}

}  // namespace
}  // namespace mvreid
