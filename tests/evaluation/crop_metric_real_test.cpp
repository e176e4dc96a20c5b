// Learned metrics on the real pedestrian crops: trained on train/ (62 identities), reported on the
// val split (28 queries, 12 gallery identities), which training never sees. The bounds are the
// issue's goal: rank-1 at least that of the deep transformer published on this split (92.9 %,
// i.e. 26 of the 28 queries) and mAP at least 60 %. The sanitizer build trains on every other
// identity only and checks looser bounds (the learned metric still far above the thesis's fixed
// distances, hist-rgb SPM: rank-1 71.4 %, mAP 31.9 %).

#include <algorithm>

#include <gtest/gtest.h>

#include "evaluation/crop_descriptors.hpp"
#include "evaluation/metric_tuning.hpp"
#include "support/test_support.hpp"

namespace mvreid {
namespace {

struct CropSets {
  std::vector<CropItem> train, query, gallery;
  Eigen::MatrixXf trainX, queryX, galleryX;
};

const CropSets* cropSets() {
  static std::unique_ptr<CropSets> sets;
  if (sets) return sets.get();
  const auto train = test::sharedFile("data/reid-crops/train");
  const auto query = test::sharedFile("data/reid-crops/val/query");
  const auto gallery = test::sharedFile("data/reid-crops/val/gallery");
  if (train.empty() || query.empty() || gallery.empty()) return nullptr;
  sets = std::make_unique<CropSets>();
  sets->train = listCropSet(train);
  if (test::leanRealDataTests()) {
    std::vector<CropItem> half;
    std::vector<std::string> names;
    for (const CropItem& c : sets->train) names.push_back(c.identity);
    names.erase(std::unique(names.begin(), names.end()), names.end());
    for (const CropItem& c : sets->train) {
      const auto at = std::find(names.begin(), names.end(), c.identity) - names.begin();
      if (at % 2 == 0) half.push_back(c);
    }
    sets->train = half;
  }
  sets->query = listCropSet(query);
  sets->gallery = listCropSet(gallery);
  const StripeDescriptorOptions o;
  sets->trainX = describeCrops(sets->train, o);
  sets->queryX = describeCrops(sets->query, o);
  sets->galleryX = describeCrops(sets->gallery, o);
  return sets.get();
}

#define MVREID_CROP_SETS(var)                                                              \
  const CropSets* var = cropSets();                                                        \
  if (!var) {                                                                              \
    if (test::sharedRequired()) FAIL() << "shared data missing: data/reid-crops";          \
    GTEST_SKIP() << "data/reid-crops not found";                                           \
  }

ReidMetrics evaluate(const CropSets& s, const LearnedMetric& m, bool crossCamera = false) {
  CropRankingOptions ro;
  ro.metric = std::make_shared<const LearnedMetric>(m);
  ro.crossCamera = crossCamera;
  return rankCrops(s.queryX, s.query, s.galleryX, s.gallery, ro);
}

TEST(CropMetricReal, XqdaOnTrainReachesTheGoalOnVal) {
  MVREID_CROP_SETS(s);
  ASSERT_EQ(s->query.size(), 28u);
  MetricTrainingOptions o;
  o.kind = MetricKind::Xqda;
  const LearnedMetric m = trainMetric(s->trainX, cropIdentityIndices(s->train), o);
  EXPECT_TRUE(m.intraSingular);  // 26,960 values, some 1,000 images: regularised
  EXPECT_GT(m.ridge, 0.0);
  // Generalised eigenvalues above 1 are at most one fewer than the identities (rank of the
  // between-identity scatter).
  EXPECT_LE(m.dimension(), m.identities - 1);
  const ReidMetrics r = evaluate(*s, m);
  std::printf("stripe + XQDA on val: rank-1 %.3f, mAP %.3f (dimension %d, %d training images)\n", r.rank1, r.mAP,
              m.dimension(), m.examples);
  EXPECT_EQ(r.queries, 28);
  if (test::leanRealDataTests()) {
    EXPECT_GE(r.rank1, 0.8);
    EXPECT_GE(r.mAP, 0.5);
  } else {
    EXPECT_GE(r.rank1 * 28, 26 - 1e-9);
    EXPECT_GE(r.mAP, 0.60);
  }
  // Cross-camera queries (the same person's images of the query's camera left out) are harder.
  const ReidMetrics cross = evaluate(*s, m, true);
  EXPECT_LE(cross.mAP, r.mAP);
  EXPECT_GE(cross.rank1, 0.6);
}

TEST(CropMetricReal, KissmeAndPlainDistanceOfTheSameDescriptor) {
  MVREID_CROP_SETS(s);
  MetricTrainingOptions o;
  o.kind = MetricKind::Kissme;
  o.dimension = 200;
  const ReidMetrics k = evaluate(*s, trainMetric(s->trainX, cropIdentityIndices(s->train), o));
  CropRankingOptions plain;
  const ReidMetrics e = rankCrops(s->queryX, s->query, s->galleryX, s->gallery, plain);
  std::printf("stripe on val: KISSME rank-1 %.3f mAP %.3f; Euclidean rank-1 %.3f mAP %.3f\n", k.rank1, k.mAP, e.rank1,
              e.mAP);
  if (test::leanRealDataTests()) {
    EXPECT_GE(k.rank1, 0.8);
    EXPECT_GE(k.mAP, 0.5);
  } else {
    EXPECT_GE(k.rank1 * 28, 26 - 1e-9);
    EXPECT_GE(k.mAP, 0.60);
  }
  // What learning adds: the metric doubles the mAP of the same descriptor's Euclidean distance.
  EXPECT_GT(k.mAP, 2.0 * e.mAP);
}

}  // namespace
}  // namespace mvreid
