#include "geometry/projection.hpp"

#include <gtest/gtest.h>

#include <random>
#include <thread>

#include <opencv2/calib3d.hpp>

#include "geometry/rig_fixture.hpp"

using namespace mvreid;

namespace {

// The camera as cv::projectPoints and cv::undistortPoints take it.
struct OpenCvCamera {
  cv::Mat K, rvec, tvec;
};
OpenCvCamera toOpenCv(const Camera& cam) {
  OpenCvCamera out;
  out.K = cv::Mat(3, 3, CV_64F);
  cv::Mat R(3, 3, CV_64F);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      out.K.at<double>(a, b) = cam.K(a, b);
      R.at<double>(a, b) = cam.R(a, b);
    }
  cv::Rodrigues(R, out.rvec);
  out.tvec = (cv::Mat_<double>(3, 1) << cam.t.x(), cam.t.y(), cam.t.z());
  return out;
}

}  // namespace

TEST(Projection, MatchesCvProjectPointsWithDistortion) {
  const Rig rig = test::circleRig(4);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const auto& cam : rig.cameras) {
    std::vector<cv::Point3d> pts;
    for (int i = 0; i < 50; ++i) pts.emplace_back(u(rng), u(rng), 1 + u(rng));
    const OpenCvCamera ocv = toOpenCv(cam);
    std::vector<cv::Point2d> expected;
    cv::projectPoints(pts, ocv.rvec, ocv.tvec, ocv.K, cam.distortion, expected);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto px = projectPoint(cam, {pts[i].x, pts[i].y, pts[i].z});
      ASSERT_TRUE(px);
      EXPECT_NEAR(px->x(), expected[i].x, 1e-7);
      EXPECT_NEAR(px->y(), expected[i].y, 1e-7);
    }
  }
}

// OpenCV's longer models: rational (8), thin prism (12) and tilted sensor (14 coefficients),
// forward against cv::projectPoints and inverted against cv::undistortPoints.
TEST(Projection, LongerDistortionModelsMatchOpenCv) {
  const Rig rig = test::circleRig(2);
  const std::vector<std::vector<double>> models = {
      {-0.2, 0.05, 0.001, -0.0005, 0.01, 0.02, -0.01, 0.005},
      {-0.2, 0.05, 0.001, -0.0005, 0.01, 0.02, -0.01, 0.005, 0.003, -0.001, 0.002, 0.0005},
      {-0.2, 0.05, 0.001, -0.0005, 0.01, 0.02, -0.01, 0.005, 0.003, -0.001, 0.002, 0.0005, 0.02, -0.015},
  };
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const auto& model : models) {
    Camera cam = rig.cameras[0];
    cam.distortion = model;
    const OpenCvCamera ocv = toOpenCv(cam);
    std::vector<cv::Point3d> pts;
    for (int i = 0; i < 40; ++i) pts.emplace_back(u(rng), u(rng), 1 + u(rng));
    std::vector<cv::Point2d> expected;
    cv::projectPoints(pts, ocv.rvec, ocv.tvec, ocv.K, model, expected);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto px = projectPoint(cam, {pts[i].x, pts[i].y, pts[i].z});
      ASSERT_TRUE(px);
      EXPECT_NEAR(px->x(), expected[i].x, 1e-7) << model.size() << " coefficients";
      EXPECT_NEAR(px->y(), expected[i].y, 1e-7) << model.size() << " coefficients";
    }
    std::vector<cv::Point2d> pix;
    for (int y = 20; y < cam.height; y += 110)
      for (int x = 20; x < cam.width; x += 120) pix.emplace_back(x, y);
    std::vector<cv::Point2d> cvNorm;
    cv::undistortPoints(pix, cvNorm, ocv.K, model, cv::noArray(), cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 500, 1e-15));
    for (std::size_t i = 0; i < pix.size(); ++i) {
      const Eigen::Vector2d n = pixelToNormalized(cam, {pix[i].x, pix[i].y});
      EXPECT_NEAR(n.x(), cvNorm[i].x, 1e-6) << model.size() << " coefficients";
      EXPECT_NEAR(n.y(), cvNorm[i].y, 1e-6) << model.size() << " coefficients";
    }
  }
}

TEST(Projection, PointBehindCameraHasNoPixel) {
  const Rig rig = test::circleRig(2);
  const Camera& cam = rig.cameras[0];
  const Eigen::Vector3d behind = cam.centre() - 2.0 * cam.opticalAxis();
  EXPECT_FALSE(projectPoint(cam, behind));
  EXPECT_TRUE(projectPoint(cam, cam.centre() + 2.0 * cam.opticalAxis()));
}

TEST(Projection, UndistortInvertsDistortAndMatchesOpenCv) {
  const Rig rig = test::circleRig(3);
  const Camera& cam = rig.cameras[1];
  const cv::Mat K = toOpenCv(cam).K;
  std::vector<cv::Point2d> pix;
  for (int y = 20; y < cam.height; y += 140)
    for (int x = 20; x < cam.width; x += 150) pix.emplace_back(x, y);
  std::vector<cv::Point2d> cvNorm;
  cv::undistortPoints(pix, cvNorm, K, cam.distortion, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-14));
  for (std::size_t i = 0; i < pix.size(); ++i) {
    const Eigen::Vector2d n = pixelToNormalized(cam, {pix[i].x, pix[i].y});
    EXPECT_NEAR(n.x(), cvNorm[i].x, 1e-7);
    EXPECT_NEAR(n.y(), cvNorm[i].y, 1e-7);
    // Round trip through the forward model.
    const Eigen::Vector2d d = distortNormalized(n, cam.distortion);
    const Eigen::Vector2d back(cam.K(0, 0) * d.x() + cam.K(0, 2), cam.K(1, 1) * d.y() + cam.K(1, 2));
    EXPECT_NEAR(back.x(), pix[i].x, 1e-8);
    EXPECT_NEAR(back.y(), pix[i].y, 1e-8);
  }
}

TEST(Projection, PinholeFormulaOfEq23) {
  Camera c;
  c.K << 500, 0, 320, 0, 400, 240, 0, 0, 1;
  const auto px = projectPoint(c, {0.5, -0.25, 2.0});
  ASSERT_TRUE(px);
  EXPECT_DOUBLE_EQ(px->x(), 500 * 0.25 + 320);
  EXPECT_DOUBLE_EQ(px->y(), 400 * -0.125 + 240);
}

// Undistortions are remembered per thread by their exact input and model: asked again, in any
// order and after the memory has been overrun (more pixels and more models than it holds), each
// answer is bit for bit what a thread that never undistorted anything computes.
TEST(Projection, UndistortingAgainGivesTheSameBitsAsAFreshThread) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::vector<std::vector<double>> models;
  for (int m = 0; m < 70; ++m) models.push_back({-0.2 - 0.001 * m, 0.05, 0.001, -0.0005, 0.01});
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 5000; ++i) points.emplace_back(u(rng), u(rng));
  const auto freshThread = [&](const std::vector<double>& model, std::size_t n) {
    std::vector<Eigen::Vector2d> out;
    std::thread([&] {
      for (std::size_t i = 0; i < n; ++i) out.push_back(undistortNormalized(points[i], model));
    }).join();
    return out;
  };
  const auto same = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() == b.x() && a.y() == b.y(); };
  // One model, every point twice: remembered answers and answers pushed out by others.
  const auto first = freshThread(models[0], points.size());
  for (int round = 0; round < 2; ++round)
    for (std::size_t i = 0; i < points.size(); ++i)
      ASSERT_TRUE(same(undistortNormalized(points[i], models[0]), first[i])) << "point " << i << " round " << round;
  // Many models in turn on a few points: models forgotten and learnt again.
  std::vector<std::vector<Eigen::Vector2d>> fresh;
  for (const auto& m : models) fresh.push_back(freshThread(m, 50));
  for (int round = 0; round < 2; ++round)
    for (std::size_t i = 0; i < 50; ++i)
      for (std::size_t m = 0; m < models.size(); ++m)
        ASSERT_TRUE(same(undistortNormalized(points[i], models[m]), fresh[m][i])) << "model " << m << " point " << i;
}
