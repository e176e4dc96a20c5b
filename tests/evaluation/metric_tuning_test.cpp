#include "evaluation/metric_tuning.hpp"

#include <random>
#include <set>

#include <gtest/gtest.h>

#include "util/error.hpp"

namespace mvreid {
namespace {

// 40 identities x 4 images in 8 dimensions, every dimension carrying some identity: identity
// means N(0, 4 I), image noise N(0, I). A one-dimensional metric throws most of it away.
struct Synthetic {
  Eigen::MatrixXf x;
  std::vector<CropItem> items;
};

Synthetic synthetic() {
  std::mt19937 rng(17);
  std::normal_distribution<float> n;
  Synthetic s;
  s.x.resize(160, 8);
  for (int c = 0; c < 40; ++c) {
    Eigen::VectorXf mu(8);
    for (int i = 0; i < 8; ++i) mu(i) = 2.f * n(rng);
    for (int k = 0; k < 4; ++k) {
      for (int i = 0; i < 8; ++i) s.x(c * 4 + k, i) = mu(i) + n(rng);
      CropItem it;
      it.identity = "p" + std::to_string(100 + c);
      it.camera = 1 + k % 2;
      it.view = std::to_string(it.camera) + "_" + std::to_string(k);
      it.path = it.identity + "/" + it.view + ".png";
      s.items.push_back(it);
    }
  }
  return s;
}

TEST(MetricTuning, ChoosesTheBetterSettingOnHeldOutIdentities) {
  const Synthetic s = synthetic();
  MetricTuningOptions o;
  o.base.kind = MetricKind::Kissme;
  o.dimensions = {1, 8};
  const TunedMetric t = tuneAndTrainMetric(s.x, s.items, o);
  ASSERT_EQ(t.tuning.size(), 2u);
  EXPECT_EQ(t.tuning[0].dimension, 1);
  EXPECT_LT(t.tuning[0].metrics.mAP, t.tuning[1].metrics.mAP);
  EXPECT_EQ(t.chosen.dimension, 8);
  EXPECT_EQ(t.tuningIdentities.size(), 10u);  // a quarter of 40
  EXPECT_EQ(t.fitIdentities, 30);
  // Every tuning query ranks the other tuning images only: 10 identities, 40 queries.
  EXPECT_EQ(t.tuning[1].metrics.queries, 40);
  EXPECT_EQ(t.tuning[1].metrics.galleryIdentities, 10);
  // The final metric is trained on everything.
  EXPECT_EQ(t.metric.examples, 160);
  EXPECT_EQ(t.metric.identities, 40);
  // Another seed, another split.
  o.seed = 2;
  EXPECT_NE(tuneAndTrainMetric(s.x, s.items, o).tuningIdentities, t.tuningIdentities);
}

TEST(MetricTuning, OneCandidateTrainsOnEverythingWithoutASplit) {
  const Synthetic s = synthetic();
  MetricTuningOptions o;
  const TunedMetric t = tuneAndTrainMetric(s.x, s.items, o);
  EXPECT_TRUE(t.tuning.empty());
  EXPECT_TRUE(t.tuningIdentities.empty());
  EXPECT_EQ(t.metric.examples, 160);
}

TEST(MetricTuning, SettingsThatLearnNothingAreNeverChosen) {
  const Synthetic s = synthetic();
  MetricTuningOptions o;
  o.base.kind = MetricKind::Xqda;
  o.base.minEigenvalue = 1e6;  // no direction separates people that much
  o.regularisations = {0.001, 0.01};
  try {
    tuneAndTrainMetric(s.x, s.items, o);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "regularisation");
  }
  MetricTuningOptions bad;
  bad.tuneFraction = 1.0;
  EXPECT_THROW(checkMetricTuningOptions(bad), Error);
  bad = {};
  bad.dimensions = {-1};
  EXPECT_THROW(checkMetricTuningOptions(bad), Error);
}

}  // namespace
}  // namespace mvreid
