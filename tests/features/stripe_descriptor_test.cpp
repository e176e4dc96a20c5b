#include "features/stripe_descriptor.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

StripeDescriptorOptions plain() {
  StripeDescriptorOptions o;
  o.illumination = Illumination::None;
  return o;
}

// OpenCV's own HSV bin of a colour (8-bit HSV, H in [0,180)).
int hsvBin(const cv::Vec3b& bgr, int bins) {
  cv::Mat px(1, 1, CV_8UC3, cv::Scalar(bgr[0], bgr[1], bgr[2])), hsv;
  cv::cvtColor(px, hsv, cv::COLOR_BGR2HSV);
  const cv::Vec3b h = hsv.at<cv::Vec3b>(0, 0);
  return (std::min(bins - 1, h[0] * bins / 180) * bins + h[1] * bins / 256) * bins + h[2] * bins / 256;
}

cv::Mat randomImage(std::mt19937& rng, cv::Size size) {
  cv::Mat m(size, CV_8UC3);
  std::uniform_int_distribution<int> u(0, 255);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) m.at<cv::Vec3b>(y, x) = cv::Vec3b(u(rng), u(rng), u(rng));
  cv::GaussianBlur(m, m, cv::Size(5, 5), 1.5);
  return m;
}

TEST(StripeDescriptor, LomoLayoutHas26960Values) {
  // LOMO's published length: 24 + 11 + 5 stripes of 10 x 10 windows (stride 5) over 128 x 48 and
  // its two halvings, each 8^3 HSV bins and two 3^4-bin SILTP histograms.
  const StripeDescriptorOptions o;
  EXPECT_EQ(stripeCount(o, 0), 24);
  EXPECT_EQ(stripeCount(o, 1), 11);
  EXPECT_EQ(stripeCount(o, 2), 5);
  EXPECT_EQ(stripeDescriptorLength(o), 26960);
  std::mt19937 rng(1);
  EXPECT_EQ(stripeDescriptor(randomImage(rng, {48, 128})).size(), 26960u);
}

TEST(StripeDescriptor, UniformImageHasOneBinPerStripe) {
  const StripeDescriptorOptions o = plain();
  const cv::Vec3b colour(40, 160, 220);
  const cv::Mat image(128, 48, CV_8UC3, cv::Scalar(colour[0], colour[1], colour[2]));
  const std::vector<float> d = stripeDescriptor(image, {}, o);
  const int stripes = stripeCount(o), bins = 512, bin = hsvBin(colour, 8);
  // Every stripe's maximum is a whole window (100 pixels) in the colour's bin and in SILTP
  // pattern 0 (all neighbours equal); after log and unit length each is 1/sqrt(stripes).
  const float expected = static_cast<float>(1.0 / std::sqrt(stripes));
  for (int s = 0; s < stripes; ++s)
    for (int b = 0; b < bins; ++b)
      ASSERT_NEAR(d[static_cast<std::size_t>(s * bins + b)], b == bin ? expected : 0.f, 1e-6) << s << " " << b;
  for (int r = 0; r < 2; ++r)
    for (int s = 0; s < stripes; ++s)
      for (int p = 0; p < 81; ++p)
        ASSERT_NEAR(d[static_cast<std::size_t>(stripeHsvLength(o) + r * stripeSiltpLength(o) + s * 81 + p)],
                    p == 0 ? expected : 0.f, 1e-6);
}

TEST(StripeDescriptor, TwoColourImageCountsWindowOverlapPerStripe) {
  // Top half colour A, bottom half colour B: a stripe whose windows start at row y0 holds
  // clamp(boundary - y0, 0, 10) rows of A in each of its windows (10 pixels a row), the rest B.
  StripeDescriptorOptions o = plain();
  o.siltpRadii = {};
  const cv::Vec3b a(200, 30, 30), b(20, 200, 60);
  cv::Mat image(128, 48, CV_8UC3, cv::Scalar(b[0], b[1], b[2]));
  image.rowRange(0, 64).setTo(cv::Scalar(a[0], a[1], a[2]));
  const std::vector<float> d = stripeDescriptor(image, {}, o);
  const int binA = hsvBin(a, 8), binB = hsvBin(b, 8);
  ASSERT_NE(binA, binB);
  std::vector<double> expected(d.size(), 0.0);
  int stripe = 0;
  for (int s = 0; s < o.scales; ++s) {
    const int boundary = 64 >> s;
    for (int w = 0; w < stripeCount(o, s); ++w, ++stripe) {
      const int rowsA = std::clamp(boundary - w * o.stride, 0, o.window);
      expected[static_cast<std::size_t>(stripe * 512 + binA)] = std::log1p(10.0 * rowsA);
      expected[static_cast<std::size_t>(stripe * 512 + binB)] = std::log1p(10.0 * (o.window - rowsA));
    }
  }
  double norm = 0;
  for (double v : expected) norm += v * v;
  norm = std::sqrt(norm);
  for (std::size_t i = 0; i < d.size(); ++i) ASSERT_NEAR(d[i], expected[i] / norm, 1e-6) << i;
}

TEST(StripeDescriptor, SiltpPatternsOfAStepEdge) {
  // Bright rows above a dark half: a pixel within `radius` above the edge sees its lower
  // neighbour darker (code 2 at position 1: pattern 2 * 3 = 6); one within `radius` below sees
  // its upper neighbour brighter (code 1 at position 3: pattern 27); every other pixel 0.
  cv::Mat grey(40, 30, CV_8U, cv::Scalar(50));
  grey.rowRange(0, 20).setTo(cv::Scalar(200));
  for (int radius : {1, 3, 5}) {
    const cv::Mat p = siltpPatterns(grey, {}, radius, 0.3);
    for (int y = 0; y < grey.rows; ++y)
      for (int x = 0; x < grey.cols; ++x) {
        const int expected = (y < 20 && y + radius >= 20) ? 6 : (y >= 20 && y - radius < 20) ? 27 : 0;
        ASSERT_EQ(p.at<std::uint16_t>(y, x), expected) << radius << " " << x << "," << y;
      }
  }
  // Within tau: a 20 % step is "equal" at tau 0.3, a pattern at tau 0.1.
  cv::Mat soft(20, 20, CV_8U, cv::Scalar(100));
  soft.rowRange(0, 10).setTo(cv::Scalar(120));
  EXPECT_EQ(cv::countNonZero(siltpPatterns(soft, {}, 2, 0.3)), 0);
  EXPECT_GT(cv::countNonZero(siltpPatterns(soft, {}, 2, 0.1)), 0);
}

TEST(StripeDescriptor, SiltpIsInvariantToScalingTheIntensity) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> u(0, 127);
  cv::Mat grey(64, 32, CV_8U), doubled(64, 32, CV_8U);
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) {
      grey.at<uchar>(y, x) = static_cast<uchar>(u(rng));
      doubled.at<uchar>(y, x) = static_cast<uchar>(2 * grey.at<uchar>(y, x));
    }
  for (int radius : {3, 5}) {
    const cv::Mat a = siltpPatterns(grey, {}, radius, 0.3), b = siltpPatterns(doubled, {}, radius, 0.3);
    EXPECT_EQ(cv::countNonZero(a != b), 0) << radius;
    EXPECT_GT(cv::countNonZero(a), 0);
  }
}

TEST(StripeDescriptor, MaxPoolingIgnoresHorizontalShiftsByTheStride) {
  // A band moved along its stripes by whole strides: the windows that hold it change, the
  // largest count of each bin in each stripe does not.
  StripeDescriptorOptions o = plain();
  o.scales = 1;
  cv::Mat a(128, 48, CV_8UC3, cv::Scalar(90, 90, 90));
  cv::Mat b = a.clone();
  a(cv::Rect(8, 20, 4, 80)).setTo(cv::Scalar(20, 40, 230));
  b(cv::Rect(28, 20, 4, 80)).setTo(cv::Scalar(20, 40, 230));
  const auto da = stripeDescriptor(a, {}, o), db = stripeDescriptor(b, {}, o);
  ASSERT_EQ(da.size(), db.size());
  for (std::size_t i = 0; i < da.size(); ++i) ASSERT_EQ(da[i], db[i]) << i;
  // Moved up by a stripe instead, it is another descriptor.
  cv::Mat c(128, 48, CV_8UC3, cv::Scalar(90, 90, 90));
  c(cv::Rect(8, 0, 4, 80)).setTo(cv::Scalar(20, 40, 230));
  EXPECT_NE(stripeDescriptor(c, {}, o), da);
}

TEST(StripeDescriptor, PixelsOutsideTheMaskChangeNothing) {
  std::mt19937 rng(11);
  const cv::Mat person = randomImage(rng, {48, 128});
  cv::Mat mask(128, 48, CV_8U, cv::Scalar(0));
  cv::ellipse(mask, cv::Point(24, 64), cv::Size(17, 58), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  cv::Mat other = randomImage(rng, {48, 128});
  person.copyTo(other, mask);
  for (Illumination ill : {Illumination::None, Illumination::Retinex}) {
    StripeDescriptorOptions o;
    o.illumination = ill;
    const auto a = stripeDescriptor(person, mask, o), b = stripeDescriptor(other, mask, o);
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << illuminationName(ill) << " " << i;
    // Without the mask the backgrounds differ.
    EXPECT_NE(stripeDescriptor(person, {}, o), stripeDescriptor(other, {}, o));
  }
  // A mask that keeps nothing describes nothing.
  const auto none = stripeDescriptor(person, cv::Mat(128, 48, CV_8U, cv::Scalar(0)));
  EXPECT_TRUE(std::all_of(none.begin(), none.end(), [](float v) { return v == 0.f; }));
}

double distance(const std::vector<float>& a, const std::vector<float>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

TEST(StripeDescriptor, RetinexCancelsAGlobalGainAndAShading) {
  std::mt19937 rng(21);
  const cv::Mat bright = randomImage(rng, {48, 128});
  cv::Mat dim, shaded = bright.clone();
  bright.convertTo(dim, CV_8UC3, 0.45);
  for (int y = 0; y < shaded.rows; ++y)  // the light falls off from top to bottom
    for (int x = 0; x < shaded.cols; ++x) {
      cv::Vec3b& p = shaded.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) p[c] = cv::saturate_cast<uchar>(p[c] * (1.0 - 0.5 * y / shaded.rows));
    }
  const StripeDescriptorOptions retinex;
  const StripeDescriptorOptions none = plain();
  const auto hsvOnly = [](std::vector<float> v, const StripeDescriptorOptions& o) {
    v.resize(static_cast<std::size_t>(stripeHsvLength(o)));
    return v;
  };
  for (const cv::Mat* changed : {&dim, &shaded}) {
    const double withRetinex = distance(hsvOnly(stripeDescriptor(bright, {}, retinex), retinex),
                                        hsvOnly(stripeDescriptor(*changed, {}, retinex), retinex));
    const double without = distance(hsvOnly(stripeDescriptor(bright, {}, none), none),
                                    hsvOnly(stripeDescriptor(*changed, {}, none), none));
    EXPECT_LT(withRetinex, 0.5 * without);
  }
  // Hue is kept: a pure red stays red.
  const cv::Mat red(128, 48, CV_8UC3, cv::Scalar(0, 0, 150));
  const cv::Mat out = normaliseIllumination(red, {}, retinex);
  const cv::Vec3b p = out.at<cv::Vec3b>(64, 24);
  EXPECT_EQ(p[0], 0);
  EXPECT_EQ(p[1], 0);
}

TEST(StripeDescriptor, OptionsNoImageCanUseAreRefusedNamingTheField) {
  auto field = [](StripeDescriptorOptions o) {
    try {
      checkStripeDescriptorOptions(o);
    } catch (const Error& e) {
      return e.field();
    }
    return std::string("(accepted)");
  };
  StripeDescriptorOptions o;
  EXPECT_EQ(field(o), "(accepted)");
  o.window = 0;
  EXPECT_EQ(field(o), "window");
  o = {};
  o.stride = 11;
  EXPECT_EQ(field(o), "stride");
  o = {};
  o.scales = 4;  // 16 x 6 holds no 10-pixel window
  EXPECT_EQ(field(o), "scales");
  o = {};
  o.siltpRadii = {0};
  EXPECT_EQ(field(o), "siltp_radii");
  o = {};
  o.hsvBins = 17;
  EXPECT_EQ(field(o), "hsv_bins");
  o = {};
  o.siltpTau = 1.0;
  EXPECT_EQ(field(o), "siltp_tau");
  o = {};
  o.retinexSigmas = {};
  EXPECT_EQ(field(o), "retinex_sigmas");
  EXPECT_THROW(stripeDescriptor(cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(stripeDescriptor(cv::Mat(10, 10, CV_8UC3), cv::Mat(5, 5, CV_8U)), std::invalid_argument);
}

}  // namespace
}  // namespace mvreid
