#include "evaluation/cmc.hpp"

#include <algorithm>
#include <set>

namespace mvreid {

double CmcCurve::nAuc() const {
  if (rate.empty()) return 0.0;
  double s = 0;
  for (double r : rate) s += r;
  return s / static_cast<double>(rate.size());
}

int identityRank(const QueryRanking& ranking) {
  std::set<int> seen;
  for (int id : ranking.rankedIdentities) {
    if (id == ranking.identity) return static_cast<int>(seen.size()) + 1;
    seen.insert(id);
  }
  return 0;
}

double averagePrecision(const QueryRanking& ranking) {
  int hits = 0;
  double sum = 0;
  for (std::size_t i = 0; i < ranking.rankedIdentities.size(); ++i) {
    if (ranking.rankedIdentities[i] != ranking.identity) continue;
    ++hits;
    sum += static_cast<double>(hits) / static_cast<double>(i + 1);
  }
  return hits ? sum / hits : 0.0;
}

CmcCurve cmcFromRanks(const std::vector<int>& ranks, int maxRank) {
  CmcCurve c;
  c.rate.assign(static_cast<std::size_t>(std::max(maxRank, 0)), 0.0);
  if (ranks.empty()) return c;
  for (int r : ranks)
    if (r >= 1)
      for (int k = r; k <= maxRank; ++k) c.rate[static_cast<std::size_t>(k - 1)] += 1.0;
  for (double& v : c.rate) v /= static_cast<double>(ranks.size());
  return c;
}

ReidMetrics evaluateRankings(const std::vector<QueryRanking>& rankings) {
  ReidMetrics m;
  std::set<int> gallery;
  for (const QueryRanking& q : rankings) gallery.insert(q.rankedIdentities.begin(), q.rankedIdentities.end());
  m.galleryIdentities = static_cast<int>(gallery.size());
  std::vector<int> ranks;
  double apSum = 0;
  for (const QueryRanking& q : rankings) {
    const int r = identityRank(q);
    if (r == 0) {
      ++m.skippedQueries;
      continue;
    }
    ranks.push_back(r);
    apSum += averagePrecision(q);
  }
  m.queries = static_cast<int>(ranks.size());
  m.cmc = cmcFromRanks(ranks, m.galleryIdentities);
  m.rank1 = m.cmc.rank1();
  m.nAuc = m.cmc.nAuc();
  m.mAP = m.queries ? apSum / m.queries : 0.0;
  return m;
}

}  // namespace mvreid
