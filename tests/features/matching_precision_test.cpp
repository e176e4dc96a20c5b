// Nearest-neighbour matching of SIFT and SURF between a real image and a scaled and
// translated copy whose homography is known.

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "features/descriptor.hpp"
#include "features/sift.hpp"
#include "features/surf.hpp"
#include "support/test_support.hpp"

namespace mvreid {
namespace {

double euclid(const std::vector<float>& a, const std::vector<float>& b) { return descriptorDistance(a, b, DistanceKind::Euclidean); }

double precision(const std::vector<std::vector<float>>& a, const std::vector<std::vector<float>>& b) {
  int correct = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::size_t best = 0;
    double bestD = 1e300;
    for (std::size_t k = 0; k < b.size(); ++k) {
      const double d = euclid(a[i], b[k]);
      if (d < bestD) bestD = d, best = k;
    }
    correct += best == i;
  }
  return static_cast<double>(correct) / static_cast<double>(a.size());
}

struct Pair {
  cv::Mat image, warped;
  std::vector<cv::Point2f> points, mapped;
  double scale = 1.3;
};

Pair makePair(const cv::Mat& image) {
  Pair p;
  p.image = image;
  const double tx = 17.25, ty = -9.5;
  const cv::Matx23d A(p.scale, 0, tx, 0, p.scale, ty);  // the homography [A; 0 0 1]
  cv::warpAffine(image, p.warped, A, cv::Size(static_cast<int>(image.cols * p.scale), static_cast<int>(image.rows * p.scale)),
                 cv::INTER_LINEAR);
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(grey, corners, 300, 0.01, 7);
  for (const cv::Point2f& c : corners) {
    const cv::Point2f m(static_cast<float>(A(0, 0) * c.x + A(0, 2)), static_cast<float>(A(1, 1) * c.y + A(1, 2)));
    if (c.x < 16 || c.y < 16 || c.x > image.cols - 16 || c.y > image.rows - 16) continue;
    if (m.x < 20 || m.y < 20 || m.x > p.warped.cols - 20 || m.y > p.warped.rows - 20) continue;
    p.points.push_back(c);
    p.mapped.push_back(m);
  }
  return p;
}

TEST(MatchingPrecision, SiftAndSurfAboveEightyPercentUnderScaleAndTranslation) {
  MVREID_SHARED_FILE(path, "data/parse/im0101.jpg");
  const cv::Mat img = cv::imread(path.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  const Pair p = makePair(img);
  ASSERT_GE(p.points.size(), 40u);
  const float side = 32.f;

  std::vector<SiftKeypoint> s0, s1;
  std::vector<SurfKeypoint> u0, u1;
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    s0.push_back({p.points[i], side});
    s1.push_back({p.mapped[i], side * static_cast<float>(p.scale)});
    u0.push_back({p.points[i], surfScaleForPatch(side)});
    u1.push_back({p.mapped[i], surfScaleForPatch(side * static_cast<float>(p.scale))});
  }
  const double sift = precision(computeSift(p.image, s0), computeSift(p.warped, s1));
  const double surf = precision(computeSurf(p.image, u0), computeSurf(p.warped, u1));
  const double surf128 = precision(computeSurf(p.image, u0, true), computeSurf(p.warped, u1, true));
  RecordProperty("sift_precision", std::to_string(sift));
  RecordProperty("surf_precision", std::to_string(surf));
  std::printf("keypoints %zu: SIFT %.3f SURF %.3f SURF-128 %.3f\n", p.points.size(), sift, surf, surf128);
  EXPECT_GT(sift, 0.8);
  EXPECT_GT(surf, 0.8);
  EXPECT_GT(surf128, 0.8);
}

TEST(Sift, OneDescriptorPerKeypointUnitScaled) {
  MVREID_SHARED_FILE(path, "data/parse/im0101.jpg");
  const cv::Mat img = cv::imread(path.string(), cv::IMREAD_COLOR);
  const auto d = computeSift(img, {{{50.f, 60.f}, 24.f}, {{1.f, 1.f}, 24.f}, {{100.f, 100.f}, 12.f}});
  ASSERT_EQ(d.size(), 3u);
  for (const auto& v : d) {
    ASSERT_EQ(v.size(), 128u);
    double n = 0;
    for (float x : v) n += x * x;
    EXPECT_GT(n, 0.0);
  }
  EXPECT_GT(euclid(d[0], d[2]), 0.0);
}

}  // namespace
}  // namespace mvreid

namespace mvreid {
namespace {

// computeSift works on the region around the keypoints; a full-image cv::SIFT gives the same.
TEST(Sift, EqualsOpenCvOnTheWholeImage) {
  MVREID_SHARED_FILE(path, "data/parse/im0101.jpg");
  const cv::Mat img = cv::imread(path.string(), cv::IMREAD_COLOR);
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  const std::vector<SiftKeypoint> kps = {{{90.f, 95.f}, 24.f}, {{110.f, 120.f}, 18.f}, {{70.f, 60.f}, 30.f}};
  const auto ours = computeSift(img, kps);
  std::vector<cv::KeyPoint> cvk;
  for (const auto& k : kps) cvk.emplace_back(k.center, siftKeypointSize(k.patchSide), 0.f);
  cv::Mat ref;
  cv::SIFT::create()->compute(grey, cvk, ref);
  ASSERT_EQ(ref.rows, 3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 128; ++c) EXPECT_NEAR(ours[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)], ref.at<float>(r, c), 1.0) << r << "," << c;
}

}  // namespace
}  // namespace mvreid
