// Parity of the parts detector with the original release's own outputs
// (../shared/pbd-reference: every candidate above -1 and the NMS result per image).

#include "pose/parts_detector.hpp"

#include "pose/kernel_variant.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "support/pbd_reference.hpp"
#include "support/test_support.hpp"

namespace mvreid {
namespace {

using test::readReferenceCsv;
using test::sameAsReference;

// Every reference candidate above -1 and the NMS output of one reference image; `found`, if
// given, receives the port's candidates.
void checkParity(const std::string& name, std::vector<PartsDetection>* found = nullptr) {
  MVREID_SHARED_FILE(modelPath, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(png, "pbd-reference/" + name + ".png");
  MVREID_SHARED_FILE(allCsv, "pbd-reference/" + name + ".all.csv.gz");
  MVREID_SHARED_FILE(nmsCsv, "pbd-reference/" + name + ".nms.csv");

  static const PartsDetector detector(readPartsModel(modelPath));
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  const auto dets = detector.detectAll(rgbImageFromMat(image), -1.0, 2);
  if (found) *found = dets;

  // All candidates above -1: the same set.
  const auto ref = readReferenceCsv(allCsv);
  ASSERT_FALSE(ref.empty()) << "cannot read " << allCsv;
  EXPECT_LE(std::abs(static_cast<double>(dets.size()) - static_cast<double>(ref.size())), 0.005 * ref.size())
      << "port " << dets.size() << " vs reference " << ref.size();
  // Index the port's candidates by root box corner for the set comparison.
  std::multimap<std::pair<long, long>, int> byRoot;
  for (int i = 0; i < static_cast<int>(dets.size()); ++i)
    byRoot.emplace(std::make_pair(std::lround(dets[i].parts[0].x1 * 10), std::lround(dets[i].parts[0].y1 * 10)), i);
  std::size_t matched = 0;
  for (const auto& r : ref) {
    const auto key = std::make_pair(std::lround((r[0] - 1) * 10), std::lround((r[1] - 1) * 10));
    bool found = false;
    for (auto [it, end] = byRoot.equal_range(key); it != end && !found; ++it) found = sameAsReference(dets[it->second], r);
    matched += found;
  }
  EXPECT_GE(static_cast<double>(matched), 0.995 * ref.size()) << matched << " of " << ref.size() << " matched";

  // NMS output: same detections, best first.
  const auto refNms = readReferenceCsv(nmsCsv);
  ASSERT_FALSE(refNms.empty());
  const auto pick = nonMaximumSuppression(dets, 0.1);
  ASSERT_EQ(pick.size(), refNms.size());
  for (std::size_t i = 0; i < pick.size(); ++i) {
    std::string why;
    EXPECT_TRUE(sameAsReference(dets[pick[i]], refNms[i], &why)) << "NMS detection " << i << ": " << why;
  }
}

class PbdParity : public ::testing::TestWithParam<std::string> {};

TEST_P(PbdParity, MatchesOriginal) { checkParity(GetParam()); }

// Every kernel variant this CPU runs keeps parity, and the SIMD ones find the very same
// candidates, bit for bit.
TEST(PbdParityVariants, MatchOriginalAndSimdVariantsAgree) {
  std::vector<std::vector<PartsDetection>> simd;
  for (KernelVariant v : supportedKernelVariants()) {
    SCOPED_TRACE(kernelVariantName(v));
    useKernelVariant(v);
    std::vector<PartsDetection> found;
    checkParity("im0117", &found);
    useDefaultKernelVariant();
    if (v != KernelVariant::portable) simd.push_back(std::move(found));
  }
  for (std::size_t v = 1; v < simd.size(); ++v) {
    ASSERT_EQ(simd[v].size(), simd[0].size());
    for (std::size_t i = 0; i < simd[0].size(); ++i) {
      ASSERT_EQ(simd[v][i].score, simd[0][i].score) << i;
      ASSERT_EQ(simd[v][i].level, simd[0][i].level) << i;
      for (std::size_t p = 0; p < simd[0][i].parts.size(); ++p) {
        ASSERT_EQ(simd[v][i].parts[p].x1, simd[0][i].parts[p].x1) << i << " part " << p;
        ASSERT_EQ(simd[v][i].parts[p].y1, simd[0][i].parts[p].y1) << i << " part " << p;
        ASSERT_EQ(simd[v][i].parts[p].mixture, simd[0][i].parts[p].mixture) << i << " part " << p;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Reference, PbdParity,
                         ::testing::Values("im0110", "im0111", "im0117", "im0124", "im0125"));

// Hand-made detections for the suppression rule of nms.m (release 1.4); the expected picks
// follow that file's lines: o = inter ./ area(I,:), o = max(o,[],2), I(o > overlap) = [].
PartsDetection boxes(double score, std::initializer_list<std::array<double, 4>> parts) {
  PartsDetection d;
  d.score = score;
  for (const auto& p : parts) d.parts.push_back({p[0], p[1], p[2], p[3], 0});
  return d;
}

TEST(NonMaximumSuppression, OverlapIsOverTheOtherCandidatesOwnPartArea) {
  // B lies inside the picked A: its intersection with A is all of B (100 / 100 > 0.1), so the
  // original drops it, although it covers only 1% of A. D contains the picked C: 25 / 40000 of
  // D, so D stays, although it covers all of C. Dividing by the picked part's area instead
  // would keep B and drop D.
  const std::vector<PartsDetection> dets = {
      boxes(2.0, {{0, 0, 99, 99}}),        // A
      boxes(1.0, {{10, 10, 19, 19}}),      // B
      boxes(0.5, {{200, 200, 204, 204}}),  // C
      boxes(0.4, {{150, 150, 349, 349}}),  // D
  };
  EXPECT_EQ(nonMaximumSuppression(dets, 0.1), (std::vector<int>{0, 2, 3}));
}

TEST(NonMaximumSuppression, LargestOverlapOverTheParts) {
  // Part 0 apart; part 1 of the second candidate is 12 of its 40 pixels inside the first's part
  // 1 (4 columns x 3 rows): 0.3. Suppressed at 0.25, kept at 0.35.
  const std::vector<PartsDetection> dets = {
      boxes(1.0, {{0, 0, 9, 9}, {100, 100, 109, 109}}),
      boxes(0.5, {{50, 50, 59, 59}, {106, 107, 115, 110}}),
  };
  EXPECT_EQ(nonMaximumSuppression(dets, 0.25), (std::vector<int>{0}));
  EXPECT_EQ(nonMaximumSuppression(dets, 0.35), (std::vector<int>{0, 1}));
}

TEST(NonMaximumSuppression, EqualScoresPickTheEarlierCandidate) {
  const std::vector<PartsDetection> dets = {
      boxes(0.0, {{0, 0, 9, 9}}), boxes(1.0, {{0, 0, 9, 9}}), boxes(1.0, {{1, 1, 9, 9}}), boxes(1.0, {{50, 0, 59, 9}})};
  EXPECT_EQ(nonMaximumSuppression(dets, 0.1), (std::vector<int>{1, 3}));
}

TEST(NonMaximumSuppression, KeepsAtMostTheTenThousandBestCandidates) {
  // `extra` candidates on one box, then three on boxes of their own that score lowest: the
  // original looks at the 10,000 best only, so the three survive only while they are among them.
  const auto run = [](int extra) {
    std::vector<PartsDetection> dets;
    for (int i = 0; i < extra; ++i) dets.push_back(boxes(1.0 + 1e-4 * (i % 97), {{0, 0, 9, 9}}));
    for (int i = 0; i < 3; ++i) dets.push_back(boxes(-1.0 - i, {{20.0 + 20 * i, 0, 29.0 + 20 * i, 9}}));
    return nonMaximumSuppression(dets, 0.1);
  };
  const int n = kNmsMaxCandidates;
  EXPECT_EQ(run(n - 3), (std::vector<int>{96, n - 3, n - 2, n - 1}));
  EXPECT_EQ(run(n - 2), (std::vector<int>{96, n - 2, n - 1}));
  EXPECT_EQ(run(n), (std::vector<int>{96}));
}

TEST(PartsDetector, PipelineDetectScalesBackAndKeepsTopK) {
  MVREID_SHARED_FILE(modelPath, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(png, "pbd-reference/im0124.png");
  const PartsDetector detector(readPartsModel(modelPath));
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  // Detect on a 2x upscaled copy with the pipeline's downscale to the original size: the
  // candidates must come back in the big image's pixels, about twice the direct ones.
  cv::Mat big;
  cv::resize(image, big, cv::Size(image.cols * 2, image.rows * 2), 0, 0, cv::INTER_LINEAR);
  DetectOptions opt;
  opt.targetWidth = image.cols;
  opt.targetHeight = image.rows;
  opt.topK = 5;
  DetectionTimings tm;
  const auto cands = detector.detect(big, opt, &tm);
  ASSERT_EQ(cands.size(), 5u);
  for (std::size_t i = 1; i < cands.size(); ++i) EXPECT_GE(cands[i - 1].score, cands[i].score);
  EXPECT_GT(tm.total, 0.0);
  EXPECT_GT(tm.filters, 0.0);
  // The same as detecting on the image downscaled by f = 0.5 and scaling by 1/f.
  cv::Mat small;
  cv::resize(big, small, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
  DetectOptions direct = opt;
  direct.downscale = false;
  const auto ref = detector.detect(small, direct);
  ASSERT_EQ(ref.size(), cands.size());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    EXPECT_NEAR(cands[i].score, ref[i].score, 1e-9);
    for (int j = 0; j < kJointCount; ++j) {
      ASSERT_TRUE(cands[i].skeleton.valid[j]);
      EXPECT_LT((cands[i].skeleton.joints[j] - 2.0 * ref[i].skeleton.joints[j]).norm(), 1e-9) << jointName(j);
    }
  }
  direct.downscale = false;
  direct.topK = 1;
  const auto best = detector.detect(image, direct);
  ASSERT_EQ(best.size(), 1u);
  // Joints are part box centres (head <- part 1, right wrist <- part 7).
  const auto& c = best[0];
  EXPECT_DOUBLE_EQ(c.skeleton.joints[static_cast<int>(Joint::Head)].x(), (c.parts[0].x1 + c.parts[0].x2) / 2);
  EXPECT_DOUBLE_EQ(c.skeleton.joints[static_cast<int>(Joint::RightWrist)].y(), (c.parts[6].y1 + c.parts[6].y2) / 2);
  EXPECT_DOUBLE_EQ(c.skeleton.joints[static_cast<int>(Joint::LeftAnkle)].x(), (c.parts[25].x1 + c.parts[25].x2) / 2);
}

// Several detection sizes: each size's own candidates (suppression and top-K per size), merged
// best first; the same as detecting at each size alone.
TEST(PartsDetector, DetectionScalesMergeEachSizesOwnCandidates) {
  MVREID_SHARED_FILE(modelPath, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(png, "pbd-reference/im0124.png");
  const PartsDetector detector(readPartsModel(modelPath));
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  cv::Mat big;
  cv::resize(image, big, cv::Size(image.cols * 2, image.rows * 2), 0, 0, cv::INTER_LINEAR);
  DetectOptions opt;
  opt.targetWidth = image.cols / 2.0;
  opt.targetHeight = image.rows / 2.0;
  opt.nms = true;
  opt.topK = 3;
  opt.scales = {1.0, 2.0};
  const auto merged = detector.detectParts(big, opt);
  std::vector<PartsDetection> expected;
  for (double s : {1.0, 2.0}) {
    DetectOptions one = opt;
    one.scales = {1.0};
    one.targetWidth *= s;
    one.targetHeight *= s;
    const auto at = detector.detectParts(big, one);
    ASSERT_FALSE(at.empty()) << s;
    ASSERT_LE(at.size(), 3u) << s;
    expected.insert(expected.end(), at.begin(), at.end());
  }
  std::stable_sort(expected.begin(), expected.end(),
                   [](const PartsDetection& a, const PartsDetection& b) { return a.score > b.score; });
  ASSERT_EQ(merged.size(), expected.size());
  for (std::size_t i = 0; i < merged.size(); ++i) {
    EXPECT_DOUBLE_EQ(merged[i].score, expected[i].score) << i;
    EXPECT_DOUBLE_EQ(merged[i].parts[0].x1, expected[i].parts[0].x1) << i;
    EXPECT_DOUBLE_EQ(merged[i].parts[25].y2, expected[i].parts[25].y2) << i;
  }
  DetectOptions bad = opt;
  bad.scales = {};
  EXPECT_THROW(checkDetectOptions(bad), Error);
  bad.scales = {1.0, -1.0};
  EXPECT_THROW(checkDetectOptions(bad), Error);
  EXPECT_NO_THROW(checkDetectOptions(opt));
}

TEST(PartsDetector, NmsModeReturnsTheReferenceBest) {
  MVREID_SHARED_FILE(modelPath, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(png, "pbd-reference/im0125.png");
  MVREID_SHARED_FILE(nmsCsv, "pbd-reference/im0125.nms.csv");
  const PartsDetector detector(readPartsModel(modelPath));
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  DetectOptions opt;
  opt.downscale = false;
  opt.nms = true;
  opt.topK = 0;
  const auto dets = detector.detectParts(image, opt);
  const auto ref = readReferenceCsv(nmsCsv);
  ASSERT_EQ(dets.size(), ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    std::string why;
    EXPECT_TRUE(sameAsReference(dets[i], ref[i], &why)) << why;
  }
}

TEST(PartsDetector, UpperBodyModelRuns) {
  MVREID_SHARED_FILE(modelPath, "models/BUFFY_model.mat");
  MVREID_SHARED_FILE(png, "pbd-reference/im0124.png");
  const PartsDetector detector(readPartsModel(modelPath));
  EXPECT_EQ(detector.model().partCount(), 18);
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  DetectOptions opt;
  opt.downscale = false;
  opt.threshold = -2.0;
  opt.topK = 3;
  const auto cands = detector.detect(image, opt);
  ASSERT_FALSE(cands.empty());
  for (const auto& c : cands) {
    ASSERT_EQ(c.parts.size(), 18u);
    for (const auto& b : c.parts) {
      EXPECT_GT(b.x2, b.x1);
      EXPECT_GT(b.y2, b.y1);
      EXPECT_GE(b.mixture, 0);
      EXPECT_LT(b.mixture, 6);
    }
    // No joint mapping is defined for the upper-body layout.
    EXPECT_FALSE(c.skeleton.valid[0]);
  }
}

}  // namespace
}  // namespace mvreid
