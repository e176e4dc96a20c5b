// The feature pyramid (resize, reduce and HOG) under every kernel variant this CPU runs, bit for
// bit against the portable variant, which is the original release's numerics (the pbd parity
// tests hold it to the reference detections): on the reference images, a Panoptic frame at the
// HD options' size, and random images of awkward sizes (narrower than a SIMD register, not a
// multiple of the cell size, with edges, flat runs and ties between channels and bins).

#include "pose/feature_pyramid.hpp"

#include <cstring>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pose/kernel_variant.hpp"
#include "support/test_support.hpp"

namespace mvreid {
namespace {

// Each float of a equals the one of b, bit for bit.
::testing::AssertionResult sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << a.size() << " vs " << b.size() << " values";
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(float)) != 0)
      return ::testing::AssertionFailure() << "value " << i << ": " << a[i] << " vs " << b[i];
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << a.size() << " vs " << b.size() << " values";
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0)
      return ::testing::AssertionFailure() << "value " << i << ": " << a[i] << " vs " << b[i];
  return ::testing::AssertionSuccess();
}

PartsModel pyramidModel() {
  PartsModel model;  // what the pyramid reads of the PARSE model
  model.interval = 5;
  model.sbin = 4;
  model.maxsizeX = model.maxsizeY = 5;
  return model;
}

// Random planes: smooth areas, steps, flat runs and equal channels (ties), 0..255.
RgbImage awkwardImage(int rows, int cols, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pixel(0, 255), kind(0, 5);
  RgbImage im;
  im.rows = rows;
  im.cols = cols;
  im.data.resize(static_cast<std::size_t>(3) * rows * cols);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      const std::size_t o = static_cast<std::size_t>(y) * cols + x;
      const int k = kind(rng);
      double r = pixel(rng), g = pixel(rng), b = pixel(rng);
      if (k == 0) g = b = r;                      // three equal channels
      if (k == 1) r = g = b = 100;                // flat
      if (k == 2) r = g = b = x < cols / 2 ? 0 : 255;  // a vertical step
      if (k == 3) r = g = b = (x + y) % 8 < 4 ? 40 : 200;  // diagonal stripes: bins on their boundaries
      im.plane(0)[o] = r;
      im.plane(1)[o] = g;
      im.plane(2)[o] = b;
    }
  return im;
}

// The pyramid of `image` (and HOG at another cell size) under every variant equals the portable one.
void expectSamePyramidInEveryVariant(const RgbImage& image, const std::string& what) {
  const PartsModel model = pyramidModel();
  useKernelVariant(KernelVariant::portable);
  const FeaturePyramid reference = buildFeaturePyramid(image, model, 1);
  const FeatureMap hog8 = computeHogFeatures(image, 8);
  const RgbImage reduced = reduceImage(image);
  const RgbImage resized = resizeImage(image, 0.77);
  for (KernelVariant v : supportedKernelVariants()) {
    if (v == KernelVariant::portable) continue;
    SCOPED_TRACE(what + ", " + kernelVariantName(v));
    useKernelVariant(v);
    EXPECT_TRUE(sameBits(reduceImage(image).data, reduced.data)) << "reduce";
    EXPECT_TRUE(sameBits(resizeImage(image, 0.77).data, resized.data)) << "resize";
    EXPECT_TRUE(sameBits(computeHogFeatures(image, 8).data, hog8.data)) << "HOG, cells of 8";
    // Two threads compute the octave chains in parallel: the same levels.
    for (int threads : {1, 2}) {
      const FeaturePyramid p = buildFeaturePyramid(image, model, threads);
      ASSERT_EQ(p.levels.size(), reference.levels.size());
      EXPECT_EQ(p.scales, reference.scales);
      for (std::size_t l = 0; l < p.levels.size(); ++l) {
        ASSERT_EQ(p.levels[l].rows, reference.levels[l].rows) << "level " << l;
        ASSERT_EQ(p.levels[l].cols, reference.levels[l].cols) << "level " << l;
        EXPECT_TRUE(sameBits(p.levels[l].data, reference.levels[l].data)) << "level " << l << ", threads " << threads;
      }
    }
  }
  useDefaultKernelVariant();
}

TEST(FeaturePyramidVariants, ReferenceImagesGiveTheSameFeaturesBitForBit) {
  // The sanitizer build takes two of the five (lean real-data tests).
  const std::vector<std::string> names = test::leanRealDataTests()
                                             ? std::vector<std::string>{"im0110", "im0124"}
                                             : std::vector<std::string>{"im0110", "im0111", "im0117", "im0124", "im0125"};
  for (const std::string& name : names) {
    MVREID_SHARED_FILE(png, std::string("pbd-reference/") + name + ".png");
    expectSamePyramidInEveryVariant(rgbImageFromMat(cv::imread(png.string(), cv::IMREAD_COLOR)), name);
  }
}

// A Panoptic HD frame at the size the HD options detect it (426x240 target, INTER_AREA as the
// detector downscales).
TEST(FeaturePyramidVariants, APanopticFrameGivesTheSameFeaturesBitForBit) {
  MVREID_SHARED_FILE(jpg, "data/panoptic-demo/00_03/00_03_00004500.jpg");
  const cv::Mat frame = cv::imread(jpg.string(), cv::IMREAD_COLOR);
  cv::Mat small;
  cv::resize(frame, small, cv::Size(), 240.0 / 1080, 240.0 / 1080, cv::INTER_AREA);
  expectSamePyramidInEveryVariant(rgbImageFromMat(small), std::to_string(small.cols) + "x" + std::to_string(small.rows));
}

TEST(FeaturePyramidVariants, AwkwardSizesGiveTheSameFeaturesBitForBit) {
  std::uint32_t seed = 1;
  for (auto [rows, cols] : std::vector<std::pair<int, int>>{
           {20, 20}, {21, 23}, {23, 9}, {30, 13}, {41, 37}, {64, 64}, {67, 101}, {97, 70}, {120, 161}})
    expectSamePyramidInEveryVariant(awkwardImage(rows, cols, seed++),
                                    std::to_string(cols) + "x" + std::to_string(rows));
}

}  // namespace
}  // namespace mvreid
