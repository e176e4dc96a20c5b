#include "evaluation/pose_evaluation.hpp"

#include <gtest/gtest.h>

namespace mvreid {
namespace {

Skeleton2D grid(double dx = 0.0, double dy = 0.0) {
  Skeleton2D s;
  for (int j = 0; j < kJointCount; ++j) {
    s.joints[j] = Eigen::Vector2d(20.0 * j + dx, 10.0 * (j % 3) + dy);
    s.valid[j] = true;
  }
  return s;
}

TEST(PoseEvaluation, TotalErrorIsTheSumOfJointDistances) {
  Skeleton2D truth = grid(), est = grid(3.0, 4.0);  // every joint 5 px off
  est.joints[2] += Eigen::Vector2d(-3.0, -4.0);     // one joint exact
  truth.valid[13] = false;                          // one joint not annotated
  const PoseError e = poseError(est, truth);
  EXPECT_EQ(e.joints, 13);
  EXPECT_NEAR(e.totalPx, 12 * 5.0, 1e-12);
  EXPECT_NEAR(e.jointPx[2], 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(e.jointPx[13]));
}

TEST(PoseEvaluation, MeanErrorsAndDetectionRatesPerGroup) {
  PoseEvaluation ev;
  // Series "a": two poses, 10 px and 40 px off on every joint; series "b": one pose exact.
  ev.add("a", {0, "cam1", "p1"}, grid(10, 0), grid());
  ev.add("a", {1, "cam1", "p1"}, grid(0, 40), grid());
  ev.add("b", {0, "cam1", "p1"}, grid(), grid());
  ev.addReprojectionError({1, "cam1", "p1"}, 12.5);
  const auto r = ev.report(30.0);
  ASSERT_EQ(r.series.size(), 2u);
  const SeriesSummary& a = *r.find("a");
  EXPECT_EQ(a.poses, 2);
  EXPECT_NEAR(a.meanTotalErrorPx, (14 * 10.0 + 14 * 40.0) / 2, 1e-9);
  for (int j = 0; j < kJointCount; ++j) EXPECT_NEAR(a.jointMeanErrorPx[j], 25.0, 1e-9);
  for (int g = 0; g < kJointGroupCount; ++g) {
    EXPECT_NEAR(a.detectionRate[g], 0.5, 1e-12);  // the 10 px pose is within 30 px, the 40 px one not
    EXPECT_NEAR(a.theta[g], 0.5, 1e-12);
  }
  EXPECT_EQ(a.groupCount[static_cast<int>(JointGroup::Head)], 4);  // head and neck, two poses
  const SeriesSummary& b = *r.find("b");
  EXPECT_NEAR(b.meanTotalErrorPx, 0.0, 1e-12);
  EXPECT_NEAR(b.detectionRate[0], 1.0, 1e-12);
  // Per-picture series, NaN where a series has no pose for the picture.
  ASSERT_EQ(r.pictures.size(), 2u);
  EXPECT_NEAR(r.perPictureErrorPx.at("a")[1], 14 * 40.0, 1e-9);
  EXPECT_TRUE(std::isnan(r.perPictureErrorPx.at("b")[1]));
  EXPECT_TRUE(std::isnan(r.reprojectionErrorPx[0]));
  EXPECT_NEAR(r.reprojectionErrorPx[1], 12.5, 1e-12);
}

TEST(PoseEvaluation, PicturesRunThroughCameraAfterCamera) {
  PoseEvaluation ev;
  ev.add("m", {2, "cam2", "p1"}, grid(), grid());
  ev.add("m", {5, "cam1", "p1"}, grid(), grid());
  ev.add("m", {1, "cam2", "p1"}, grid(), grid());
  const auto r = ev.report();
  ASSERT_EQ(r.pictures.size(), 3u);
  EXPECT_EQ(r.pictures[0].label(), "cam1/5/p1");
  EXPECT_EQ(r.pictures[1].label(), "cam2/1/p1");
  EXPECT_EQ(r.pictures[2].label(), "cam2/2/p1");
}

TEST(PoseEvaluation, JsonCsvAndTable) {
  PoseEvaluation ev;
  ev.add("mre", {0, "cam1", "p1"}, grid(3, 4), grid());
  ev.add("single_camera_best", {0, "cam1", "p1"}, grid(30, 40), grid());
  const auto r = ev.report(30.0);
  const auto j = poseEvaluationToJson(r);
  EXPECT_EQ(j["series"][0]["name"], "mre");
  EXPECT_NEAR(j["series"][0]["mean_total_error_px"].get<double>(), 70.0, 1e-9);
  EXPECT_NEAR(j["series"][1]["groups"]["feet"]["detection_rate"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(j["pictures"][0]["total_error_px"]["single_camera_best"].get<double>(), 700.0, 1e-9);
  EXPECT_TRUE(j["pictures"][0]["reprojection_error_px"].is_null());
  const std::string csv = perPictureCsv(r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "frameset,camera,person,mre_total_error_px,single_camera_best_total_error_px,reprojection_error_px");
  EXPECT_NE(csv.find("0,cam1,p1,70.0000,700.0000,"), std::string::npos);
  EXPECT_NE(summaryCsv(r).find("mre,detection_rate,hands,1.0000,2"), std::string::npos);
  const std::string table = poseEvaluationTable(r);
  EXPECT_NE(table.find("Right wrist"), std::string::npos);
  EXPECT_NE(table.find("Detection rate within 30 px"), std::string::npos);
}

}  // namespace
}  // namespace mvreid
