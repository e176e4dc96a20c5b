#include "features/color_histogram.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace mvreid {
namespace {

std::vector<float> randomHistogram(std::mt19937& rng, int n, double zeroFraction) {
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::vector<float> h(static_cast<std::size_t>(n));
  double sum = 0;
  for (float& v : h) {
    v = u(rng) < zeroFraction ? 0.f : u(rng);
    sum += v;
  }
  for (float& v : h) v = static_cast<float>(v / sum);
  return h;
}

double cvDistance(const std::vector<float>& a, const std::vector<float>& b, HistogramMetric m) {
  const cv::Mat ma(a, false), mb(b, false);
  switch (m) {
    case HistogramMetric::Correlation: return 1.0 - cv::compareHist(ma, mb, cv::HISTCMP_CORREL);
    case HistogramMetric::ChiSquare: return cv::compareHist(ma, mb, cv::HISTCMP_CHISQR);
    case HistogramMetric::Intersection: return 1.0 - cv::compareHist(ma, mb, cv::HISTCMP_INTERSECT);
    case HistogramMetric::Bhattacharyya: return cv::compareHist(ma, mb, cv::HISTCMP_BHATTACHARYYA);
  }
  return 0;
}

const HistogramMetric kMetrics[] = {HistogramMetric::Correlation, HistogramMetric::ChiSquare,
                                    HistogramMetric::Intersection, HistogramMetric::Bhattacharyya};

TEST(HistogramDistance, EqualsCompareHistOnRandomHistograms) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = trial % 2 ? 512 : 256;
    const auto a = randomHistogram(rng, n, 0.3), b = randomHistogram(rng, n, 0.3);
    for (HistogramMetric m : kMetrics) {
      EXPECT_NEAR(histogramDistance(a, b, m), cvDistance(a, b, m), 1e-6 * std::max(1.0, cvDistance(a, b, m)))
          << histogramMetricName(m) << " trial " << trial;
    }
  }
}

TEST(HistogramDistance, SmallerIsCloser) {
  std::mt19937 rng(3);
  const auto a = randomHistogram(rng, 64, 0.0);
  auto near = a;
  for (std::size_t i = 0; i + 1 < near.size(); i += 2) {
    const float t = 0.1f * near[i];
    near[i] -= t, near[i + 1] += t;
  }
  const auto far = randomHistogram(rng, 64, 0.0);
  for (HistogramMetric m : kMetrics) {
    EXPECT_NEAR(histogramDistance(a, a, m), 0.0, 1e-6) << histogramMetricName(m);
    EXPECT_LT(histogramDistance(a, near, m), histogramDistance(a, far, m)) << histogramMetricName(m);
  }
}

TEST(HistogramDistance, ClosedFormOnTinyHistograms) {
  const std::vector<float> a = {1.f, 0.f}, b = {0.f, 1.f};
  EXPECT_NEAR(histogramDistance(a, b, HistogramMetric::Correlation), 2.0, 1e-12);  // correlation -1
  EXPECT_NEAR(histogramDistance(a, b, HistogramMetric::ChiSquare), 1.0, 1e-12);    // (1-0)^2/1, a=0 skipped
  EXPECT_NEAR(histogramDistance(a, b, HistogramMetric::Intersection), 1.0, 1e-12);
  EXPECT_NEAR(histogramDistance(a, b, HistogramMetric::Bhattacharyya), 1.0, 1e-12);

  const std::vector<float> c = {0.5f, 0.5f}, d = {0.25f, 0.75f};
  EXPECT_NEAR(histogramDistance(c, d, HistogramMetric::ChiSquare), 0.0625 / 0.5 + 0.0625 / 0.5, 1e-7);
  EXPECT_NEAR(histogramDistance(c, d, HistogramMetric::Intersection), 1.0 - (0.5 + 0.25), 1e-7);
  EXPECT_NEAR(histogramDistance(c, d, HistogramMetric::Bhattacharyya),
              std::sqrt(1.0 - (std::sqrt(0.125) + std::sqrt(0.375))), 1e-7);
  // A flat histogram has no variance: compareHist defines its correlation as 1.
  EXPECT_NEAR(histogramDistance(c, d, HistogramMetric::Correlation), 0.0, 1e-12);

  // Three bins: a = (0.5, 0.3, 0.2), b = (0.2, 0.3, 0.5): centred (0.1667, -0.0333, -0.1333) and its
  // reverse, so correlation = (2 * -0.0222 + 0.0011) / (0.0467) = -0.9286.
  const std::vector<float> e = {0.5f, 0.3f, 0.2f}, f = {0.2f, 0.3f, 0.5f};
  const double m = 1.0 / 3.0;
  const double ce[3] = {0.5 - m, 0.3 - m, 0.2 - m}, cf[3] = {0.2 - m, 0.3 - m, 0.5 - m};
  const double corr = (ce[0] * cf[0] + ce[1] * cf[1] + ce[2] * cf[2]) /
                      (ce[0] * ce[0] + ce[1] * ce[1] + ce[2] * ce[2]);
  EXPECT_NEAR(histogramDistance(e, f, HistogramMetric::Correlation), 1.0 - corr, 1e-6);
}

TEST(ColorHistogram, MatchesCalcHistForRgb) {
  std::mt19937 rng(11);
  cv::Mat img(60, 80, CV_8UC3);
  cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(256));
  const cv::Rect patch(10, 5, 33, 21);
  const auto h = colorHistogram(img, patch, {ColorSpace::Rgb, 8});
  ASSERT_EQ(h.size(), 512u);
  cv::Mat roi = img(patch).clone(), ref;
  const int channels[] = {2, 1, 0}, sizes[] = {8, 8, 8};
  const float range[] = {0, 256};
  const float* ranges[] = {range, range, range};
  cv::calcHist(&roi, 1, channels, cv::Mat(), ref, 3, sizes, ranges);
  ref /= static_cast<double>(patch.area());
  const float* r = ref.ptr<float>();
  for (int i = 0; i < 512; ++i) EXPECT_NEAR(h[static_cast<std::size_t>(i)], r[i], 1e-6) << i;
}

TEST(ColorHistogram, MatchesCalcHistForHsv) {
  cv::Mat img(40, 40, CV_8UC3);
  cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(256));
  const cv::Rect patch(3, 4, 30, 30);
  const auto h = colorHistogram(img, patch, {ColorSpace::Hsv, 6});
  ASSERT_EQ(h.size(), 216u);
  cv::Mat hsv, ref;
  cv::cvtColor(img(patch), hsv, cv::COLOR_BGR2HSV);
  const int channels[] = {0, 1, 2}, sizes[] = {6, 6, 6};
  const float hr[] = {0, 180}, sr[] = {0, 256};
  const float* ranges[] = {hr, sr, sr};
  cv::calcHist(&hsv, 1, channels, cv::Mat(), ref, 3, sizes, ranges);
  ref /= static_cast<double>(patch.area());
  for (int i = 0; i < 216; ++i) EXPECT_NEAR(h[static_cast<std::size_t>(i)], ref.ptr<float>()[i], 1e-6) << i;
}

TEST(ColorHistogram, MaskMatchesCalcHistWithTheSameMask) {
  cv::Mat img(50, 70, CV_8UC3);
  cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(256));
  const cv::Rect patch(12, 7, 40, 30);
  cv::Mat mask = cv::Mat::zeros(patch.size(), CV_8U);
  cv::circle(mask, cv::Point(18, 14), 11, 255, cv::FILLED);
  const auto h = colorHistogram(img, patch, {ColorSpace::Rgb, 8}, mask);
  ASSERT_EQ(h.size(), 512u);
  cv::Mat roi = img(patch).clone(), ref;
  const int channels[] = {2, 1, 0}, sizes[] = {8, 8, 8};
  const float range[] = {0, 256};
  const float* ranges[] = {range, range, range};
  cv::calcHist(&roi, 1, channels, mask, ref, 3, sizes, ranges);
  ref /= static_cast<double>(cv::countNonZero(mask));
  for (int i = 0; i < 512; ++i) EXPECT_NEAR(h[static_cast<std::size_t>(i)], ref.ptr<float>()[i], 1e-6) << i;
  // Pixels outside the mask do not count, whatever their colour.
  cv::Mat other = img.clone();
  other(patch).setTo(cv::Scalar(0, 255, 0), ~mask);
  EXPECT_EQ(colorHistogram(other, patch, {ColorSpace::Rgb, 8}, mask), h);
  // An empty mask selects nothing; a mask of another size is refused.
  EXPECT_TRUE(colorHistogram(img, patch, {}, cv::Mat::zeros(patch.size(), CV_8U)).empty());
  EXPECT_THROW(colorHistogram(img, patch, {}, cv::Mat::ones(5, 5, CV_8U)), std::invalid_argument);
  EXPECT_THROW(colorHistogram(img, cv::Rect(60, 40, 20, 20), {}, cv::Mat::ones(20, 20, CV_8U)), std::invalid_argument);
}

TEST(ColorHistogram, PureColoursLandInTheirBins) {
  cv::Mat red(10, 10, CV_8UC3, cv::Scalar(0, 0, 255));  // BGR
  auto rgb = colorHistogram(red, cv::Rect(0, 0, 10, 10), {ColorSpace::Rgb, 8});
  EXPECT_FLOAT_EQ(rgb[7 * 64], 1.f);
  auto hsv = colorHistogram(red, cv::Rect(0, 0, 10, 10), {ColorSpace::Hsv, 8});
  EXPECT_FLOAT_EQ(hsv[(0 * 8 + 7) * 8 + 7], 1.f);  // H 0, S 255, V 255
  auto rg = colorHistogram(red, cv::Rect(0, 0, 10, 10), {ColorSpace::Rg, 16});
  EXPECT_FLOAT_EQ(rg[15 * 16 + 0], 1.f);  // r = 1, g = 0
  // rg-chromaticity ignores intensity: dark and bright grey share a bin.
  cv::Mat grey(4, 8, CV_8UC3, cv::Scalar(30, 30, 30));
  grey(cv::Rect(4, 0, 4, 4)).setTo(cv::Scalar(200, 200, 200));
  auto g = colorHistogram(grey, cv::Rect(0, 0, 8, 4), {ColorSpace::Rg, 16});
  EXPECT_FLOAT_EQ(g[5 * 16 + 5], 1.f);  // 1/3 * 16 = 5.33
}

TEST(ColorHistogram, DefaultsAndEmptyPatch) {
  EXPECT_EQ(histogramLength({ColorSpace::Rgb, 0}), 512);
  EXPECT_EQ(histogramLength({ColorSpace::Hsv, 0}), 512);
  EXPECT_EQ(histogramLength({ColorSpace::Rg, 0}), 256);
  cv::Mat img(10, 10, CV_8UC3, cv::Scalar::all(9));
  EXPECT_TRUE(colorHistogram(img, cv::Rect(20, 20, 5, 5)).empty());
  auto h = colorHistogram(img, cv::Rect(8, 8, 5, 5));  // clipped to 2x2
  double sum = 0;
  for (float v : h) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-6);
}

}  // namespace
}  // namespace mvreid
