#pragma once
// Re-identification metrics (§4.2): the Cumulative Matching Characteristic over ranks 1..N,
// rank-1, nAUC (eq. 4.2: the mean of the CMC over ranks 1..N) and mean average precision.
//
// A query's ranking is the list of gallery items (one or more per identity) by increasing
// distance. Its rank is the position of its identity among the gallery identities ordered by
// their first item (so N = number of distinct gallery identities and the CMC reaches 1 at N).
// AP is computed over items, as re-identification papers report mAP: the mean over the
// query's true items of the precision at each of their positions. Queries whose identity has
// no item in the gallery are left out (and counted).

#include <vector>

namespace mvreid {

struct QueryRanking {
  int identity = 0;                   // the query's true identity
  std::vector<int> rankedIdentities;  // identity of each gallery item, best match first
};

struct CmcCurve {
  std::vector<double> rate;  // rate[r - 1] = fraction of queries matched within the first r identities
  double rank1() const { return rate.empty() ? 0.0 : rate.front(); }
  double nAuc() const;       // mean of rate over ranks 1..N
};

struct ReidMetrics {
  CmcCurve cmc;
  double rank1 = 0.0;
  double nAuc = 0.0;
  double mAP = 0.0;
  int queries = 0;          // queries evaluated
  int skippedQueries = 0;   // identity absent from the gallery
  int galleryIdentities = 0;
};

// 1-based rank of the query's identity among distinct identities, 0 when absent.
int identityRank(const QueryRanking& ranking);
// Average precision over gallery items (0 when the identity is absent).
double averagePrecision(const QueryRanking& ranking);
// CMC over ranks 1..ranks from the given per-query ranks (0 = never matched).
CmcCurve cmcFromRanks(const std::vector<int>& ranks, int maxRank);

ReidMetrics evaluateRankings(const std::vector<QueryRanking>& rankings);

}  // namespace mvreid
