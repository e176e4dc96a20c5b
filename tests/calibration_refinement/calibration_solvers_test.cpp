// The calibration solvers plugin: its residual is OpenCV's projection (the cost of observations
// offset from cv::projectPoints by known amounts, with every distortion coefficient, the tilt
// included), the bundle adjustment puts perturbed cameras back where exact observations say, and
// the five-point relative pose recovers a known motion.

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "calibration_refinement/calibration_solvers.hpp"
#include "geometry/projection.hpp"
#include "geometry/rotation.hpp"
#include "support/look_at_camera.hpp"

namespace mvreid {
namespace {

// No skew: cv::projectPoints has none (the project's projection, which has, is compared with the
// residual below).
Camera distortedCamera(const std::string& id, const Eigen::Vector3d& centre, bool tilt) {
  Eigen::Matrix3d K;
  K << 1000, 0, 652.5, 0, 1010, 371.25, 0, 0, 1;
  Camera c = test::lookAtCamera(id, centre, {0, 0, 1}, K, 1280, 720);
  c.distortion = {-0.21, 0.07, 0.0012, -0.0008, -0.01, 0.02, -0.005, 0.003, 0.001, -0.0005, 0.0007, 0.0002};
  if (tilt) c.distortion.insert(c.distortion.end(), {0.01, -0.02});
  return c;
}

// cv::projectPoints of one point (with the camera's K, distortion and pose).
Eigen::Vector2d openCvProjection(const Camera& c, const Eigen::Vector3d& X) {
  cv::Mat K, R;
  cv::eigen2cv(c.K, K);
  cv::eigen2cv(c.R, R);
  cv::Mat rvec, tvec = (cv::Mat_<double>(3, 1) << c.t.x(), c.t.y(), c.t.z());
  cv::Rodrigues(R, rvec);
  std::vector<cv::Point3d> in{{X.x(), X.y(), X.z()}};
  std::vector<cv::Point2d> out;
  cv::projectPoints(in, rvec, tvec, K, c.distortion, out);
  return {out[0].x, out[0].y};
}

std::vector<Eigen::Vector3d> cloud(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), 1.0 + 0.8 * u(rng));
  return p;
}

TEST(CalibrationSolvers, CostIsOpenCvsProjectionErrorWithEveryDistortionCoefficient) {
  ASSERT_EQ(calibrationSolversProblem(), "");
  for (bool tilt : {false, true}) {
    std::vector<BundleCamera> cams{{distortedCamera("a", {4, 0.5, 2.5}, tilt), 0, -1},
                                   {distortedCamera("b", {-1, 3.8, 2.0}, tilt), 0, -1}};
    std::vector<Eigen::Vector3d> points = cloud(20, 3);
    std::vector<BundleObservation> obs;
    double expected = 0;
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 2.0);
    for (int c = 0; c < 2; ++c)
      for (int i = 0; i < static_cast<int>(points.size()); ++i) {
        const Eigen::Vector2d offset(noise(rng), noise(rng));
        const double w = 0.5 + 0.025 * i;
        obs.push_back({c, i, openCvProjection(cams[static_cast<std::size_t>(c)].camera, points[static_cast<std::size_t>(i)]) + offset, w});
        expected += 0.5 * w * offset.squaredNorm();
      }
    BundleSolveOptions o;
    o.loss = RobustLoss::Squared;
    o.maxIterations = 1;
    // Every camera held, the points free: the initial cost is the cost of the data as given.
    const BundleSolveSummary s = solveBundle(cams, points, obs, o);
    EXPECT_NEAR(s.initialCost, expected, 1e-9 * expected) << (tilt ? "tilt" : "no tilt");
  }
}

TEST(CalibrationSolvers, CostWithSkewIsTheProjectsProjectionError) {
  Camera c = distortedCamera("a", {4, 0.5, 2.5}, true);
  c.K(0, 1) = 2.5;
  std::vector<BundleCamera> cams{{c, 0, -1}};
  std::vector<Eigen::Vector3d> points = cloud(20, 4);
  std::vector<BundleObservation> obs;
  for (int i = 0; i < 20; ++i)
    obs.push_back({0, i, projectPointUnchecked(c, points[static_cast<std::size_t>(i)]) + Eigen::Vector2d(1.0, -0.5), 1.0});
  BundleSolveOptions o;
  o.loss = RobustLoss::Squared;
  o.maxIterations = 1;
  EXPECT_NEAR(solveBundle(cams, points, obs, o).initialCost, 0.5 * 20 * 1.25, 1e-9);
}

TEST(CalibrationSolvers, BundleAdjustmentPutsPerturbedCamerasBackFromExactObservations) {
  std::vector<Camera> truth{distortedCamera("a", {4, 0.5, 2.5}, false), distortedCamera("b", {-1, 3.8, 2.0}, false),
                            distortedCamera("c", {-2.5, -3.0, 2.7}, false)};
  const std::vector<Eigen::Vector3d> points = cloud(60, 11);
  std::vector<BundleObservation> obs;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < 60; ++i)
      obs.push_back({c, i, openCvProjection(truth[static_cast<std::size_t>(c)], points[static_cast<std::size_t>(i)]), 1.0});
  std::vector<BundleCamera> cams;
  for (const Camera& c : truth) cams.push_back({c, kBundleRotation | kBundleTranslation | kBundleFocal, -1});
  cams[0].refine = 0;  // the gauge: camera a, and camera b's x coordinate of t
  cams[1].fixedTranslationAxis = 0;
  for (std::size_t c = 1; c < 3; ++c) {
    cams[c].camera.R = Eigen::AngleAxisd(0.03, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix() * cams[c].camera.R;
    cams[c].camera.t += Eigen::Vector3d(0, 0.04, -0.03);
    cams[c].camera.K.topRows<2>() *= 1.02;
    cams[c].camera.K(0, 2) = truth[c].K(0, 2);
    cams[c].camera.K(1, 2) = truth[c].K(1, 2);
  }
  std::vector<Eigen::Vector3d> start = points;
  for (auto& X : start) X += Eigen::Vector3d(0.01, -0.02, 0.015);
  BundleSolveOptions o;
  o.covariance = true;
  const BundleSolveSummary s = solveBundle(cams, start, obs, o);
  ASSERT_EQ(s.status, BundleStatus::Converged) << s.message;
  EXPECT_LT(s.finalCost, 1e-12);  // residuals of 1e-7 px: where the solver stops depends on the compiler
  for (std::size_t c = 1; c < 3; ++c) {
    EXPECT_LT((cams[c].camera.R - truth[c].R).norm(), 1e-8) << truth[c].id;
    EXPECT_LT((cams[c].camera.t - truth[c].t).norm(), 1e-8) << truth[c].id;
    EXPECT_NEAR(cams[c].camera.K(0, 0), truth[c].K(0, 0), 1e-6);
  }
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_LT((start[i] - points[i]).norm(), 1e-8);
  // Exact data: the covariance is (nearly) zero but known for the free cameras only.
  EXPECT_TRUE(s.covarianceOk);
  EXPECT_EQ(s.sigma[0][0], 0.0);
}

TEST(CalibrationSolvers, CancelStopsTheSolveAndLeavesTheCamerasAsTheyWere) {
  std::vector<BundleCamera> cams{{distortedCamera("a", {4, 0.5, 2.5}, false), 0, -1},
                                 {distortedCamera("b", {-1, 3.8, 2.0}, false), kBundleRotation | kBundleTranslation, 0}};
  const Camera before = cams[1].camera;
  std::vector<Eigen::Vector3d> points = cloud(30, 2);
  std::vector<BundleObservation> obs;
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i < 30; ++i)
      obs.push_back({c, i, openCvProjection(cams[static_cast<std::size_t>(c)].camera, points[static_cast<std::size_t>(i)]) +
                               Eigen::Vector2d(3, -2), 1.0});
  std::atomic<bool> cancel{true};
  BundleSolveOptions o;
  o.progress.cancel = &cancel;
  const BundleSolveSummary s = solveBundle(cams, points, obs, o);
  EXPECT_EQ(s.status, BundleStatus::Stopped);
  EXPECT_EQ(cams[1].camera.R, before.R);
  EXPECT_EQ(cams[1].camera.t, before.t);
}

TEST(CalibrationSolvers, FivePointRelativePoseRecoversAKnownMotion) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1, -0.1).normalized()).toRotationMatrix();
  const Eigen::Vector3d t = Eigen::Vector3d(-1.0, 0.1, 0.3).normalized();
  const std::vector<Eigen::Vector3d> points = cloud(80, 9);
  std::vector<Eigen::Vector2d> a, b;
  for (const auto& P : points) {
    const Eigen::Vector3d X = P + Eigen::Vector3d(0, 0, 3);  // in front of both
    const Eigen::Vector3d Y = R * X + t;
    a.emplace_back(X.x() / X.z(), X.y() / X.z());
    b.emplace_back(Y.x() / Y.z(), Y.y() / Y.z());
  }
  // Ten outliers.
  for (int i = 0; i < 10; ++i) b[static_cast<std::size_t>(7 * i)] += Eigen::Vector2d(0.05, -0.04);
  const RelativePose pose = relativePoseFivePoint(a, b, 1e-3);
  EXPECT_LT((pose.R - R).norm(), 1e-6);
  EXPECT_LT((pose.t - t).norm(), 1e-6);
  EXPECT_EQ(pose.inlierCount, 70);
  EXPECT_FALSE(pose.inliers[0]);
  EXPECT_TRUE(pose.inliers[1]);
}

}  // namespace
}  // namespace mvreid
