// The demo's rasteriser against closed-form areas: a filled shape covers its area give or take
// the pixels its outline crosses.

#include "synthetic/raster.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace mvreid::synthetic {
namespace {

double filled(const cv::Mat& m) { return cv::countNonZero(m); }

TEST(Raster, DiscsAndLimbsCoverTheirArea) {
  cv::Mat disc(200, 200, CV_8U, cv::Scalar(0));
  fillDisc(disc, {100.3, 99.6}, 40.25, cv::Scalar(255), cv::LINE_8);
  EXPECT_NEAR(filled(disc), M_PI * 40.25 * 40.25, 0.75 * 2 * M_PI * 40.25);

  // A capsule of equal radii: a 2r x L rectangle and two half discs.
  cv::Mat limb(200, 300, CV_8U, cv::Scalar(0));
  const double r = 12.5, length = 150;
  fillCapsule(limb, {70, 100}, {70 + length * std::cos(0.3), 100 + length * std::sin(0.3)}, r, r, cv::Scalar(255),
              cv::LINE_8);
  const double area = 2 * r * length + M_PI * r * r;
  EXPECT_NEAR(filled(limb), area, 0.75 * (2 * length + 2 * M_PI * r));

  // A quadrilateral with subpixel corners: its shoelace area.
  cv::Mat quad(100, 100, CV_8U, cv::Scalar(0));
  fillPolygon(quad, {{10.25, 10.5}, {80.5, 15.75}, {70.25, 90.5}, {15.5, 70.25}}, cv::Scalar(255), cv::LINE_8);
  const double shoelace = 0.5 * std::abs((10.25 * 15.75 - 80.5 * 10.5) + (80.5 * 90.5 - 70.25 * 15.75) +
                                         (70.25 * 70.25 - 15.5 * 90.5) + (15.5 * 10.5 - 10.25 * 70.25));
  EXPECT_NEAR(filled(quad), shoelace, 0.75 * 4 * 70);  // sides of about 70 px
}

TEST(Raster, ShadedColourScalesAndClamps) {
  const cv::Scalar s = shadedColour({100, 200, 50}, 1.5);
  EXPECT_DOUBLE_EQ(s[0], 150);
  EXPECT_DOUBLE_EQ(s[1], 255);
  EXPECT_DOUBLE_EQ(s[2], 75);
}

}  // namespace
}  // namespace mvreid::synthetic
