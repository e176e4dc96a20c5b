#include "pose/feature_pyramid.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace mvreid {
namespace {

RgbImage constantImage(int rows, int cols, double v) {
  RgbImage im;
  im.rows = rows;
  im.cols = cols;
  im.data.assign(static_cast<std::size_t>(3) * rows * cols, v);
  return im;
}

TEST(FeaturePyramid, BgrBecomesPlanarRgb) {
  cv::Mat bgr(2, 3, CV_8UC3, cv::Scalar(10, 20, 30));
  const RgbImage im = rgbImageFromMat(bgr);
  EXPECT_EQ(im.plane(0)[0], 30);  // red
  EXPECT_EQ(im.plane(1)[4], 20);
  EXPECT_EQ(im.plane(2)[5], 10);  // blue
}

TEST(FeaturePyramid, ResizeAndReduceAverage) {
  // Area averaging keeps a constant image constant, and the sizes round as the original.
  const RgbImage c = constantImage(37, 53, 100.0);
  const RgbImage r = resizeImage(c, 0.7);
  EXPECT_EQ(r.rows, static_cast<int>(std::round(37 * 0.7)));
  EXPECT_EQ(r.cols, static_cast<int>(std::round(53 * 0.7)));
  for (double v : r.data) ASSERT_NEAR(v, 100.0, 1e-9);
  const RgbImage h = reduceImage(c);
  EXPECT_EQ(h.rows, 19);
  EXPECT_EQ(h.cols, 27);
  for (double v : h.data) ASSERT_NEAR(v, 100.0, 1e-9);
  // Scale 1 is the identity.
  RgbImage g = constantImage(5, 4, 0);
  for (std::size_t i = 0; i < g.data.size(); ++i) g.data[i] = static_cast<double>(i);
  EXPECT_EQ(resizeImage(g, 1.0).data, g.data);
}

TEST(FeaturePyramid, HogOfFlatAndEdgeImages) {
  const FeatureMap flat = computeHogFeatures(constantImage(40, 48, 50.0), 4);
  EXPECT_EQ(flat.rows, 8);
  EXPECT_EQ(flat.cols, 10);
  for (float v : flat.data) ASSERT_EQ(v, 0.0f);
  // A vertical step (dark left, bright right): gradients along +x, orientation bin 0.
  RgbImage edge = constantImage(40, 48, 0.0);
  for (int c = 0; c < 3; ++c)
    for (int y = 0; y < 40; ++y)
      for (int x = 24; x < 48; ++x) edge.plane(c)[y * 48 + x] = 200.0;
  const FeatureMap f = computeHogFeatures(edge, 4);
  const float* cell = f.cell(4, 5);  // cells cover pixels 4..44; the step lies in cell x 5
  int best = 0;
  for (int o = 1; o < 18; ++o)
    if (cell[o] > cell[best]) best = o;
  EXPECT_EQ(best, 0);
  EXPECT_GT(cell[18], 0.0f);  // contrast-insensitive bin 0
  EXPECT_EQ(cell[31], 0.0f);
}

TEST(FeaturePyramid, LevelsScalesAndBoundaryPadding) {
  PartsModel model;
  model.interval = 5;
  model.sbin = 4;
  model.maxsizeX = model.maxsizeY = 5;
  const RgbImage im = constantImage(120, 160, 80.0);
  const FeaturePyramid p = buildFeaturePyramid(im, model, 2);
  const double sc = std::pow(2.0, 1.0 / 5);
  const int expected = 1 + static_cast<int>(std::floor(std::log(120.0 / 20) / std::log(sc)));
  ASSERT_EQ(static_cast<int>(p.levels.size()), expected);
  EXPECT_EQ(p.padx, 3);
  EXPECT_EQ(p.pady, 3);
  for (std::size_t i = 0; i < p.levels.size(); ++i) {
    EXPECT_NEAR(p.scales[i], 4 * std::pow(sc, static_cast<double>(i)), 1e-9);
    const auto& l = p.levels[i];
    for (int y = 0; y < l.rows; ++y)
      for (int x = 0; x < l.cols; ++x) {
        const bool border = y < 4 || y >= l.rows - 4 || x < 4 || x >= l.cols - 4;
        ASSERT_EQ(l.cell(y, x)[31], border ? 1.0f : 0.0f) << "level " << i;
      }
  }
  // Level 0 is the image itself: round(120/4) - 2 cells plus padding.
  EXPECT_EQ(p.levels[0].rows, 30 - 2 + 8);
  EXPECT_EQ(p.levels[0].cols, 40 - 2 + 8);
}

}  // namespace
}  // namespace mvreid
