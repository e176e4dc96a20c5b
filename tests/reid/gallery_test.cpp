#include "reid/gallery.hpp"
#include "util/error.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace mvreid {
namespace {

std::vector<float> randomDescriptor(std::mt19937& rng, int n, bool histogram) {
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::vector<float> v(static_cast<std::size_t>(n));
  double s = 0;
  for (float& x : v) {
    x = histogram ? (u(rng) < 0.5f ? 0.f : u(rng)) : u(rng) - 0.5f;
    s += histogram ? x : x * x;
  }
  const double f = histogram ? 1.0 / s : 1.0 / std::sqrt(s);
  for (float& x : v) x = static_cast<float>(x * f);
  return v;
}

SkeletonSignature randomSignature(std::mt19937& rng, int views, int n, bool histogram) {
  SkeletonSignature s;
  std::uniform_real_distribution<double> u(0, 1);
  for (int v = 0; v < views; ++v) {
    const int camera = static_cast<int>(rng() % 3);
    for (int j = 0; j < kJointCount; ++j)
      if (u(rng) < 0.8) s.add(j, camera, v, randomDescriptor(rng, n, histogram));
  }
  return s;
}

TEST(Gallery, EqualsReferenceMatchingForEveryDistanceAndStrategy) {
  std::mt19937 rng(5);
  for (DistanceKind dist : allDistances()) {
    const bool hist = dist != DistanceKind::Euclidean;
    const int n = hist ? 67 : 64;  // odd length exercises the kernels' tails
    Gallery g(dist);
    std::vector<SkeletonSignature> models;
    for (int i = 0; i < 80; ++i) {
      models.push_back(randomSignature(rng, 1 + i % 4, n, hist));
      g.add(i, models.back());
    }
    const SkeletonSignature q = randomSignature(rng, 3, n, hist);
    for (MatchingStrategy s : {MatchingStrategy::Spm, MatchingStrategy::Fsm, MatchingStrategy::FsmSameCamera}) {
      MatchingOptions o;
      o.strategy = s;
      o.distance = dist;
      const auto fast1 = g.distances(q, s, o.theta, 1);
      const auto fast2 = g.distances(q, s, o.theta, 2);
      for (int i = 0; i < 80; ++i) {
        const double ref = signatureDistance(q, models[static_cast<std::size_t>(i)], o);
        if (std::isinf(ref)) {
          EXPECT_TRUE(std::isinf(fast1[static_cast<std::size_t>(i)]));
        } else {
          EXPECT_NEAR(fast1[static_cast<std::size_t>(i)], ref, 1e-4 * std::max(1.0, ref))
              << distanceName(dist) << " " << strategyName(s) << " model " << i;
        }
        EXPECT_EQ(fast1[static_cast<std::size_t>(i)], fast2[static_cast<std::size_t>(i)]);
      }
    }
  }
}

TEST(Gallery, RankSortsByDistance) {
  std::mt19937 rng(9);
  Gallery g(DistanceKind::Correlation);
  for (int i = 0; i < 30; ++i) g.add(i % 10, randomSignature(rng, 2, 32, true));
  const SkeletonSignature q = randomSignature(rng, 2, 32, true);
  const auto r = g.rank(q, MatchingStrategy::Spm, defaultJointTheta());
  ASSERT_EQ(r.size(), 30u);
  for (std::size_t i = 1; i < r.size(); ++i) EXPECT_LE(r[i - 1].distance, r[i].distance);
  for (const auto& m : r) EXPECT_EQ(m.identity, m.entry % 10);
}

TEST(Gallery, SelfMatchIsNearestAndLengthChecked) {
  std::mt19937 rng(2);
  Gallery g(DistanceKind::Bhattacharyya);
  std::vector<SkeletonSignature> models;
  for (int i = 0; i < 20; ++i) {
    models.push_back(randomSignature(rng, 3, 48, true));
    g.add(i, models.back());
  }
  for (int i = 0; i < 20; ++i) {
    const auto r = g.rank(models[static_cast<std::size_t>(i)], MatchingStrategy::Fsm, defaultJointTheta());
    EXPECT_EQ(r.front().identity, i);
    EXPECT_NEAR(r.front().distance, 0.0, 1e-3);
  }
  SkeletonSignature wrong;
  wrong.add(0, 0, 0, std::vector<float>(10, 0.1f));
  EXPECT_THROW(g.add(99, wrong), Error);
  EXPECT_THROW(g.distances(wrong, MatchingStrategy::Spm, defaultJointTheta()), Error);
}

}  // namespace
}  // namespace mvreid
