#include "reid/reid_evaluation.hpp"

#include <algorithm>
#include <set>

#include "util/error.hpp"

namespace mvreid {

std::vector<SkeletonSignature> extractSignatures(const std::vector<PersonObservation>& observations,
                                                 const DescriptorOptions& options) {
  std::vector<SkeletonSignature> out;
  out.reserve(observations.size());
  for (const PersonObservation& o : observations) out.push_back(extractSignature(o.views, options));
  return out;
}

ReidEvaluation evaluateReid(const std::vector<PersonObservation>& observations,
                            const std::vector<SkeletonSignature>& signatures, const std::vector<int>& galleryFramesets,
                            const MatchingOptions& matching, int threads) {
  if (signatures.size() != observations.size())
    throw Error("", "re-identification", "signatures", "one signature per observation expected");
  const std::set<int> galleryFs(galleryFramesets.begin(), galleryFramesets.end());
  ReidEvaluation ev;
  ev.galleryFramesets = static_cast<int>(galleryFs.size());

  std::map<std::string, SkeletonSignature> models;
  for (std::size_t i = 0; i < observations.size(); ++i)
    if (galleryFs.count(observations[i].frameset) && !signatures[i].empty()) {
      SkeletonSignature& m = models[observations[i].person];
      m.kind = signatures[i].kind;
      m.merge(signatures[i]);
    }
  if (models.empty())
    throw Error("", "re-identification", "gallery", "no person with descriptors in the gallery frame-sets");

  Gallery gallery(matching.distance);
  std::map<std::string, int> identityIndex;
  for (const auto& [person, model] : models) {
    identityIndex[person] = static_cast<int>(ev.galleryIdentities.size());
    ev.galleryIdentities.push_back(person);
    gallery.add(identityIndex[person], model, person);
  }

  std::vector<QueryRanking> rankings;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const PersonObservation& o = observations[i];
    if (galleryFs.count(o.frameset) || signatures[i].empty()) continue;
    const auto ranked = gallery.rank(signatures[i], matching.strategy, matching.theta, threads);
    QueryRanking qr;
    const auto it = identityIndex.find(o.person);
    qr.identity = it == identityIndex.end() ? -1 : it->second;
    ReidQueryResult res;
    res.frameset = o.frameset;
    res.person = o.person;
    for (const GalleryMatch& m : ranked) {
      qr.rankedIdentities.push_back(m.identity);
      res.top.push_back(ev.galleryIdentities[static_cast<std::size_t>(m.identity)]);
      res.distances.push_back(m.distance);
    }
    res.rank = identityRank(qr);
    rankings.push_back(std::move(qr));
    ev.queries.push_back(std::move(res));
  }
  if (rankings.empty())
    throw Error("", "re-identification", "queries", "no observation with descriptors outside the gallery frame-sets");
  ev.metrics = evaluateRankings(rankings);
  // Every gallery identity counts for N, also when no query ranks them all.
  if (ev.metrics.galleryIdentities != static_cast<int>(ev.galleryIdentities.size())) {
    std::vector<int> ranks;
    for (const ReidQueryResult& q : ev.queries)
      if (q.rank > 0) ranks.push_back(q.rank);
    ev.metrics.galleryIdentities = static_cast<int>(ev.galleryIdentities.size());
    ev.metrics.cmc = cmcFromRanks(ranks, ev.metrics.galleryIdentities);
    ev.metrics.rank1 = ev.metrics.cmc.rank1();
    ev.metrics.nAuc = ev.metrics.cmc.nAuc();
  }
  return ev;
}

}  // namespace mvreid
