// The demo's sensor: Gaussian noise of the stated sigma, saturating 8-bit quantisation.

#include "synthetic/sensor_noise.hpp"

#include <gtest/gtest.h>

namespace mvreid::synthetic {
namespace {

TEST(SensorNoise, GaussianWithTheStatedSigmaThenClipped) {
  cv::RNG rng(5);
  const cv::Mat flat(200, 200, CV_32FC3, cv::Scalar(100.4, 100.4, 100.4));
  const cv::Mat out = exposeWithNoise(flat, rng);
  ASSERT_EQ(out.type(), CV_8UC3);
  cv::Scalar mean, sd;
  cv::meanStdDev(out.reshape(1), mean, sd);
  EXPECT_NEAR(mean[0], 100.4, 0.1);
  // Rounding to whole grey levels adds 1/12 to the variance.
  EXPECT_NEAR(sd[0], std::sqrt(kSensorNoiseSigma * kSensorNoiseSigma + 1.0 / 12), 0.05);

  const cv::Mat bright(10, 10, CV_32FC3, cv::Scalar(400, -50, 128));
  const cv::Mat clipped = exposeWithNoise(bright, rng);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) {
      EXPECT_EQ(clipped.at<cv::Vec3b>(y, x)[0], 255);
      EXPECT_EQ(clipped.at<cv::Vec3b>(y, x)[1], 0);
    }
  // The same stream state, the same frame.
  cv::RNG a(9), b(9);
  EXPECT_EQ(cv::norm(exposeWithNoise(flat, a), exposeWithNoise(flat, b), cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace mvreid::synthetic
