#include "features/surf.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "support/test_support.hpp"

namespace mvreid {
namespace {

// Bay et al.'s upright descriptor evaluated literally: every Haar response summed pixel by
// pixel (no integral image), pixels outside the image replicated from the border.
std::vector<float> slowSurf(const cv::Mat& grey, cv::Point2f c, float s, bool extended) {
  auto pixel = [&](int x, int y) {
    x = std::clamp(x, 0, grey.cols - 1);
    y = std::clamp(y, 0, grey.rows - 1);
    return static_cast<double>(grey.at<float>(y, x));
  };
  const int L = std::max(2, 2 * static_cast<int>(std::lround(s)));
  const double sigma = 3.3 * s;
  std::vector<double> v(extended ? 128 : 64, 0.0);
  for (int k = 0; k < 20; ++k) {
    for (int i = 0; i < 20; ++i) {
      const double ox = (i - 9.5) * s, oy = (k - 9.5) * s;
      const int cx = static_cast<int>(std::lround(c.x + ox)), cy = static_cast<int>(std::lround(c.y + oy));
      double left = 0, right = 0, top = 0, bottom = 0;
      for (int y = cy - L / 2; y < cy + L / 2; ++y) {
        for (int x = cx - L / 2; x < cx + L / 2; ++x) {
          const double p = pixel(x, y);
          (x < cx ? left : right) += p;
          (y < cy ? top : bottom) += p;
        }
      }
      const double tiny = 1e-6 * (std::abs(left) + std::abs(right));
      double rx = right - left, ry = bottom - top;
      if (std::abs(rx) <= tiny) rx = 0;
      if (std::abs(ry) <= tiny) ry = 0;
      const double w = std::exp(-(ox * ox + oy * oy) / (2 * sigma * sigma));
      const double dx = w * rx, dy = w * ry;
      const int r = (k / 5) * 4 + i / 5;
      if (!extended) {
        v[r * 4 + 0] += dx;
        v[r * 4 + 1] += dy;
        v[r * 4 + 2] += std::abs(dx);
        v[r * 4 + 3] += std::abs(dy);
      } else {
        const int base = r * 8 + (dy < 0 ? 0 : 2);
        v[base] += dx;
        v[base + 1] += std::abs(dx);
        const int base2 = r * 8 + (dx < 0 ? 4 : 6);
        v[base2] += dy;
        v[base2 + 1] += std::abs(dy);
      }
    }
  }
  double n = 0;
  for (double x : v) n += x * x;
  n = std::sqrt(n);
  std::vector<float> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<float>(v[i] / n);
  return out;
}

double l2(const std::vector<float>& a, const std::vector<float>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

const std::vector<SurfKeypoint> kKeypoints = {
    {{100.f, 120.f}, 1.2f}, {{55.3f, 200.7f}, 2.0f}, {{150.f, 80.f}, 3.4f},
    {{3.f, 5.f}, 1.5f},       // reaches outside the image: replicated border
    {{120.f, 260.f}, 0.6f}};  // smallest wavelet (L = 2)

TEST(Surf, EqualsSlowEvaluationOnRealImage) {
  MVREID_SHARED_FILE(path, "data/parse/im0101.jpg");
  const cv::Mat img = cv::imread(path.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  const cv::Mat grey = surfGrey(img);
  for (bool extended : {false, true}) {
    const auto fast = computeSurf(img, kKeypoints, extended);
    ASSERT_EQ(fast.size(), kKeypoints.size());
    for (std::size_t i = 0; i < kKeypoints.size(); ++i) {
      const auto slow = slowSurf(grey, kKeypoints[i].center, kKeypoints[i].scale, extended);
      ASSERT_EQ(fast[i].size(), extended ? 128u : 64u);
      for (std::size_t d = 0; d < slow.size(); ++d)
        EXPECT_NEAR(fast[i][d], slow[d], 1e-5) << "keypoint " << i << " value " << d << " extended " << extended;
    }
  }
}

TEST(Surf, InvariantToBrightnessOffsetAndContrastScale) {
  MVREID_SHARED_FILE(path, "data/parse/im0101.jpg");
  const cv::Mat grey = surfGrey(cv::imread(path.string(), cv::IMREAD_COLOR));
  cv::Mat brighter = grey + 37.0, contrast = grey * 0.45, both = grey * 1.7 - 20.0;
  for (bool extended : {false, true}) {
    const auto ref = computeSurf(grey, kKeypoints, extended);
    for (const cv::Mat* changed : {&brighter, &contrast, &both}) {
      const auto got = computeSurf(*changed, kKeypoints, extended);
      for (std::size_t i = 0; i < ref.size(); ++i) EXPECT_LT(l2(ref[i], got[i]), 1e-4) << i;
    }
  }
  // 8-bit images round, so only nearly equal: far closer than any other keypoint's descriptor.
  cv::Mat grey8, changed8;
  grey.convertTo(grey8, CV_8U);
  grey8.convertTo(changed8, CV_8U, 0.8, 25);
  const auto a = computeSurf(grey8, kKeypoints), b = computeSurf(changed8, kKeypoints);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT(l2(a[i], b[i]), 0.2) << i;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (k != i) {
        EXPECT_LT(l2(a[i], b[i]), 0.5 * l2(a[i], b[k])) << i << " vs " << k;
      }
  }
}

TEST(Surf, UnitLengthAndFlatPatch) {
  cv::Mat flat(50, 50, CV_8U, cv::Scalar(90));
  const auto d = computeSurf(flat, {{{25.f, 25.f}, 1.f}});
  for (float v : d[0]) EXPECT_EQ(v, 0.f);
  cv::Mat ramp(50, 50, CV_32F);
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < 50; ++x) ramp.at<float>(y, x) = static_cast<float>(x);
  const auto r = computeSurf(ramp, {{{25.f, 25.f}, 1.f}});
  double n = 0;
  for (int i = 0; i < 64; ++i) {
    n += r[0][i] * r[0][i];
    if (i % 4 == 1 || i % 4 == 3) {
      EXPECT_NEAR(r[0][i], 0.f, 1e-6);  // no vertical change
    }
    if (i % 4 == 0) {
      EXPECT_NEAR(r[0][i], r[0][i + 2], 1e-6);  // dx > 0 everywhere
    }
  }
  EXPECT_NEAR(n, 1.0, 1e-6);
}

}  // namespace
}  // namespace mvreid
