#include "geometry/triangulation.hpp"

#include <gtest/gtest.h>

#include <random>

#include <opencv2/calib3d.hpp>

#include "geometry/projection.hpp"
#include "geometry/rig_fixture.hpp"

using namespace mvreid;

namespace {
std::vector<Observation> observe(const Rig& rig, const Eigen::Vector3d& X) {
  std::vector<Observation> obs;
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) obs.push_back({i, *projectPoint(rig.cameras[i], X), 1.0});
  return obs;
}
}  // namespace

TEST(Triangulation, ExactOnNoiselessSyntheticRigs) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 2; n <= 8; ++n) {
    const Rig rig = test::circleRig(n);
    for (int i = 0; i < 30; ++i) {
      const Eigen::Vector3d X(u(rng), u(rng), 1 + u(rng));
      const auto result = triangulate(rig, observe(rig, X));
      ASSERT_TRUE(result) << result.failure;
      EXPECT_LT((*result.point - X).norm(), 1e-9) << "n = " << n;
      ASSERT_EQ(result.reprojectionErrorPx.size(), static_cast<std::size_t>(n));
      for (double e : result.reprojectionErrorPx) EXPECT_LT(e, 1e-6);
    }
  }
}

TEST(Triangulation, NoisyErrorWithinBound) {
  // 1 px Gaussian noise at f = 800 and ~5 m: one ray's lateral error is ~6 mm; with 5 views
  // spread around the point the 3D error stays well under 2 cm.
  const Rig rig = test::circleRig(5, 5.0, false);
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0, 1.0);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  double sum = 0;
  const int trials = 300;
  for (int i = 0; i < trials; ++i) {
    const Eigen::Vector3d X(u(rng), u(rng), 1 + u(rng));
    auto obs = observe(rig, X);
    for (auto& o : obs) o.pixel += Eigen::Vector2d(noise(rng), noise(rng));
    const auto result = triangulate(rig, obs);
    ASSERT_TRUE(result);
    const double err = (*result.point - X).norm();
    EXPECT_LT(err, 0.03);
    sum += err;
    EXPECT_LT(result.meanReprojectionErrorPx(), 3.0);
  }
  EXPECT_LT(sum / trials, 0.012);
}

TEST(Triangulation, TwoViewsAgreeWithCvTriangulatePoints) {
  const Rig rig = test::circleRig(2, 4.0, false);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::normal_distribution<double> noise(0, 0.5);
  cv::Mat P0(3, 4, CV_64F), P1(3, 4, CV_64F);
  const Matrix34d A = rig.cameras[0].projectionMatrix(), B = rig.cameras[1].projectionMatrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      P0.at<double>(r, c) = A(r, c);
      P1.at<double>(r, c) = B(r, c);
    }
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d X(u(rng), u(rng), 1 + u(rng));
    auto obs = observe(rig, X);
    for (auto& o : obs) o.pixel += Eigen::Vector2d(noise(rng), noise(rng));
    cv::Mat x0 = (cv::Mat_<double>(2, 1) << obs[0].pixel.x(), obs[0].pixel.y());
    cv::Mat x1 = (cv::Mat_<double>(2, 1) << obs[1].pixel.x(), obs[1].pixel.y());
    cv::Mat Xh;
    cv::triangulatePoints(P0, P1, x0, x1, Xh);
    const Eigen::Vector3d cvX(Xh.at<double>(0) / Xh.at<double>(3), Xh.at<double>(1) / Xh.at<double>(3),
                              Xh.at<double>(2) / Xh.at<double>(3));
    const auto result = triangulate(rig, obs);
    ASSERT_TRUE(result);
    // Both are algebraic minimisers of slightly different residuals: they agree to well under a millimetre.
    EXPECT_LT((*result.point - cvX).norm(), 1e-3);
  }
}

TEST(Triangulation, WeightedVariantFollowsTheConfidentViews) {
  const Rig rig = test::circleRig(3, 5.0, false);
  const Eigen::Vector3d X(0.2, 0.1, 1.2);
  auto obs = observe(rig, X);
  obs[2].pixel += Eigen::Vector2d(40, -30);  // a wrong observation
  TriangulationOptions weighted;
  weighted.weighted = true;
  auto plain = triangulate(rig, obs);
  obs[2].weight = 0.0;
  auto down = triangulate(rig, obs, weighted);
  ASSERT_TRUE(plain);
  ASSERT_TRUE(down);
  EXPECT_GT((*plain.point - X).norm(), 0.01);
  EXPECT_LT((*down.point - X).norm(), 1e-9);
  // Its reprojection error is still reported for the down-weighted view.
  EXPECT_GT(down.reprojectionErrorPx[2], 30.0);
}

TEST(Triangulation, RejectsDegenerateInput) {
  const Rig rig = test::circleRig(3, 5.0, false);
  const Eigen::Vector3d X(0, 0, 1);
  auto obs = observe(rig, X);
  auto one = std::vector<Observation>{obs[0]};
  EXPECT_FALSE(triangulate(rig, one));
  EXPECT_NE(triangulate(rig, one).failure.find("two views"), std::string::npos);

  // Two observations from the same camera: parallel rays.
  std::vector<Observation> same = {obs[0], obs[0]};
  const auto parallel = triangulate(rig, same);
  EXPECT_FALSE(parallel);
  EXPECT_NE(parallel.failure.find("parallel"), std::string::npos) << parallel.failure;

  // Rays that meet behind a camera: mirror the image points through the principal point.
  Rig two = test::circleRig(2, 5.0, false);
  const Eigen::Vector3d behind0 = two.cameras[0].centre() - 3.0 * two.cameras[0].opticalAxis() +
                                  Eigen::Vector3d(0.3, 0.2, 0.1);
  std::vector<Observation> back;
  for (std::size_t i = 0; i < 2; ++i) back.push_back({i, projectPointUnchecked(two.cameras[i], behind0), 1.0});
  const auto behind = triangulate(two, back);
  EXPECT_FALSE(behind);
  EXPECT_NE(behind.failure.find("behind"), std::string::npos) << behind.failure;

  auto nan = obs;
  nan[1].pixel.x() = std::nan("");
  EXPECT_FALSE(triangulate(rig, nan));
}

TEST(Triangulation, FirstCameraWorldKeepsProjections) {
  const Rig rig = test::circleRig(4);
  const Rig local = toCameraWorld(rig, 0);
  EXPECT_LT((local.cameras[0].R - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_LT(local.cameras[0].t.norm(), 1e-15);
  const Eigen::Vector3d X(0.3, -0.2, 1.4);
  const Eigen::Vector3d Xlocal = rig.cameras[0].R * X + rig.cameras[0].t;
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const auto a = projectPoint(rig.cameras[i], X), b = projectPoint(local.cameras[i], Xlocal);
    ASSERT_TRUE(a && b);
    EXPECT_LT((*a - *b).norm(), 1e-9);
  }
}
