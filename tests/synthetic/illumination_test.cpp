// Per-camera illumination: the gains of the map against the model's closed form.

#include "synthetic/illumination.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace mvreid::synthetic {
namespace {

TEST(Illumination, MapFollowsGainGradientAndVignette) {
  const Illumination light{{0.9, 1.0, 1.1}, 1.2, 0.2, 0.3};
  const int w = 641, h = 481;  // odd: a pixel at the exact centre
  const cv::Mat map = illuminationMap(light, w, h);
  ASSERT_EQ(map.type(), CV_32FC3);
  const cv::Vec3f centre = map.at<cv::Vec3f>(240, 320);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], 1.2 * light.cast[c], 1e-5);
  // Corners: r = 1, the vignette darkens fully; left and right differ by the gradient.
  const double left = 1.2 * (1 - 0.1) * (1 - 0.3), right = 1.2 * (1 + 0.1) * (1 - 0.3);
  EXPECT_NEAR(map.at<cv::Vec3f>(0, 0)[1], left, 1e-5);
  EXPECT_NEAR(map.at<cv::Vec3f>(h - 1, w - 1)[1], right, 1e-5);
}

TEST(Illumination, EveryCameraHasItsOwnLight) {
  for (std::size_t a = 0; a < 16; ++a) {
    const Illumination la = illuminationOf(a);
    EXPECT_GT(la.gain, 0.7);
    EXPECT_LT(la.gain, 1.25);
    EXPECT_LT(std::abs(la.gradient), 0.3);
    EXPECT_LT(la.vignette, 0.4);
    for (std::size_t b = 0; b < a; ++b) {
      const Illumination lb = illuminationOf(b);
      EXPECT_GT(std::abs(la.gain - lb.gain) + cv::norm(la.cast - lb.cast) + std::abs(la.gradient - lb.gradient), 0.02)
          << a << " vs " << b;
    }
  }
}

TEST(Illumination, IlluminateMultipliesPerPixel) {
  cv::Mat image(2, 2, CV_8UC3, cv::Scalar(100, 50, 200));
  cv::Mat map(2, 2, CV_32FC3, cv::Scalar(0.5, 2.0, 1.5));
  const cv::Mat lit = illuminate(image, map);
  EXPECT_FLOAT_EQ(lit.at<cv::Vec3f>(1, 1)[0], 50.f);
  EXPECT_FLOAT_EQ(lit.at<cv::Vec3f>(1, 1)[1], 100.f);
  EXPECT_FLOAT_EQ(lit.at<cv::Vec3f>(1, 1)[2], 300.f);  // not clipped yet
}

}  // namespace
}  // namespace mvreid::synthetic
