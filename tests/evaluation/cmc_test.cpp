#include "evaluation/cmc.hpp"

#include <gtest/gtest.h>

namespace mvreid {
namespace {

TEST(Cmc, RanksCountDistinctIdentities) {
  EXPECT_EQ(identityRank({3, {3, 1, 2}}), 1);
  EXPECT_EQ(identityRank({3, {1, 1, 1, 2, 3}}), 3);  // identity 1 appears three times: one rank
  EXPECT_EQ(identityRank({9, {1, 2}}), 0);
}

TEST(Cmc, AveragePrecisionByHand) {
  // True items at positions 1 and 3: (1/1 + 2/3) / 2.
  EXPECT_NEAR(averagePrecision({1, {1, 0, 1, 2}}), (1.0 + 2.0 / 3.0) / 2.0, 1e-12);
  EXPECT_NEAR(averagePrecision({2, {0, 1, 2}}), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(averagePrecision({5, {0, 1}}), 0.0);
}

TEST(Cmc, CurveRank1AndNAuc) {
  // Four queries over identities {0,1,2}: ranks 1, 1, 2, 3.
  const std::vector<QueryRanking> q = {
      {0, {0, 1, 2}}, {1, {1, 2, 0}}, {2, {0, 2, 1}}, {0, {2, 1, 0}}, {7, {0, 1, 2}}};
  const ReidMetrics m = evaluateRankings(q);
  ASSERT_EQ(m.cmc.rate.size(), 3u);
  EXPECT_DOUBLE_EQ(m.cmc.rate[0], 0.5);
  EXPECT_DOUBLE_EQ(m.cmc.rate[1], 0.75);
  EXPECT_DOUBLE_EQ(m.cmc.rate[2], 1.0);
  EXPECT_DOUBLE_EQ(m.rank1, 0.5);
  EXPECT_DOUBLE_EQ(m.nAuc, (0.5 + 0.75 + 1.0) / 3.0);
  EXPECT_DOUBLE_EQ(m.mAP, (1.0 + 1.0 + 0.5 + 1.0 / 3.0) / 4.0);
  EXPECT_EQ(m.queries, 4);
  EXPECT_EQ(m.skippedQueries, 1);
  EXPECT_EQ(m.galleryIdentities, 3);
}

TEST(Cmc, RandomRankingIsNearChance) {
  // Rank r with probability 1/N each: CMC(r) = r / N, nAUC = (N + 1) / (2N).
  std::vector<int> ranks;
  const int n = 10;
  for (int r = 1; r <= n; ++r) ranks.push_back(r);
  const CmcCurve c = cmcFromRanks(ranks, n);
  for (int r = 1; r <= n; ++r) EXPECT_NEAR(c.rate[static_cast<std::size_t>(r - 1)], r / 10.0, 1e-12);
  EXPECT_NEAR(c.nAuc(), (n + 1) / (2.0 * n), 1e-12);
}

}  // namespace
}  // namespace mvreid
