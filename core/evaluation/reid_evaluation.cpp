#include "evaluation/reid_evaluation.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

#include "util/error.hpp"
#include "util/index_list.hpp"

namespace mvreid {

std::vector<SkeletonSignature> extractSignatures(const std::vector<PersonObservation>& observations,
                                                 const DescriptorOptions& options) {
  checkDescriptorOptions(options);
  std::vector<SkeletonSignature> out;
  out.reserve(observations.size());
  for (const PersonObservation& o : observations) out.push_back(extractSignature(o.views, options));
  return out;
}

GallerySelection GallerySelection::forQueries(int query, const std::vector<int>& framesets) const {
  if (!leaveOneOut) return *this;
  GallerySelection g;
  for (int f : framesets)
    if (f != query) g.all.push_back(f);
  return g;
}

std::vector<int> observedFramesets(const std::vector<PersonObservation>& observations) {
  std::set<int> s;
  for (const PersonObservation& o : observations) s.insert(o.frameset);
  return {s.begin(), s.end()};
}

bool GallerySelection::contains(int frameset, const std::string& person) const {
  if (std::find(all.begin(), all.end(), frameset) != all.end()) return true;
  const auto it = perPerson.find(person);
  return it != perPerson.end() && std::find(it->second.begin(), it->second.end(), frameset) != it->second.end();
}

int GallerySelection::framesetCount() const {
  std::set<int> s(all.begin(), all.end());
  for (const auto& [person, list] : perPerson) s.insert(list.begin(), list.end());
  return static_cast<int>(s.size());
}


GallerySelection parseGallerySelection(const std::string& text, const std::string& field, const std::vector<int>* available) {
  GallerySelection g;
  if (text == kLeaveOneOutGallery) {
    g.leaveOneOut = true;
    return g;
  }
  if (text.find_first_of("=:") == std::string::npos) {
    g.all = parseIndexList(text, field, available, "frame-set");
  } else {
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ';')) {
      if (item.empty()) continue;
      const auto eq = item.find_first_of("=:");
      if (eq == std::string::npos || eq == 0)
        throw Error("", "", field, "expected person=frame-sets (e.g. p1=0,4;p2=3) but got \"" + item + "\"");
      auto& list = g.perPerson[item.substr(0, eq)];
      const auto parsed = parseIndexList(item.substr(eq + 1), field, available, "frame-set");
      list.insert(list.end(), parsed.begin(), parsed.end());
    }
  }
  if (g.framesetCount() == 0) throw Error("", "", field, "no gallery frame-set given");
  return g;
}

std::map<std::string, SkeletonSignature> galleryModels(const std::vector<PersonObservation>& observations,
                                                       const std::vector<SkeletonSignature>& signatures,
                                                       const GallerySelection& selection,
                                                       std::map<std::string, std::vector<int>>* used) {
  std::map<std::string, SkeletonSignature> models;
  for (std::size_t i = 0; i < observations.size() && i < signatures.size(); ++i)
    if (selection.contains(observations[i].frameset, observations[i].person) && !signatures[i].empty()) {
      SkeletonSignature& m = models[observations[i].person];
      m.kind = signatures[i].kind;
      m.merge(signatures[i]);
      if (used) (*used)[observations[i].person].push_back(static_cast<int>(i));
    }
  return models;
}

namespace {

// Models per person (the usable observations the selection holds), then every usable observation
// of a frame-set outside the selection ranked by the factory's ranker.
ReidEvaluation evaluateSelection(const std::vector<PersonObservation>& observations, const std::vector<bool>& usable,
                                 const GallerySelection& selection, const RankerFactory& factory) {
  std::set<int> galleryFs(selection.all.begin(), selection.all.end());
  for (const auto& [person, list] : selection.perPerson) galleryFs.insert(list.begin(), list.end());
  ReidEvaluation ev;
  ev.galleryFramesets = static_cast<int>(galleryFs.size());

  GalleryModelsOf models;
  for (std::size_t i = 0; i < observations.size(); ++i)
    if (usable[i] && selection.contains(observations[i].frameset, observations[i].person))
      models[observations[i].person].push_back(static_cast<int>(i));
  if (models.empty())
    throw Error("", "re-identification", "gallery", "no person with descriptors in the gallery frame-sets");
  std::map<std::string, int> identityIndex;
  for (const auto& [person, used] : models) {
    identityIndex[person] = static_cast<int>(ev.galleryIdentities.size());
    ev.galleryIdentities.push_back(person);
    ev.galleryObservations.push_back(used);
  }
  const std::unique_ptr<GalleryRanker> ranker = factory(models);

  std::vector<QueryRanking> rankings;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const PersonObservation& o = observations[i];
    if (galleryFs.count(o.frameset) || !usable[i]) continue;
    const auto ranked = ranker->rank(i);
    QueryRanking qr;
    const auto it = identityIndex.find(o.person);
    qr.identity = it == identityIndex.end() ? -1 : it->second;
    ReidQueryResult res;
    res.frameset = o.frameset;
    res.person = o.person;
    res.observation = static_cast<int>(i);
    for (const GalleryMatch& m : ranked) {
      qr.rankedIdentities.push_back(m.identity);
      res.top.push_back(ev.galleryIdentities[static_cast<std::size_t>(m.identity)]);
      res.distances.push_back(m.distance);
      res.topObservations.push_back(ev.galleryObservations[static_cast<std::size_t>(m.identity)].front());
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

// The signatures' ranker: one Gallery of the merged signatures of each model.
class SignatureRanker : public GalleryRanker {
public:
  SignatureRanker(const std::vector<SkeletonSignature>& signatures, const GalleryModelsOf& models,
                  const MatchingOptions& matching, int threads)
      : signatures_(signatures), matching_(matching), threads_(threads), gallery_(matching.distance) {
    int index = 0;
    for (const auto& [person, used] : models) {
      SkeletonSignature model;
      for (int i : used) {
        model.kind = signatures[static_cast<std::size_t>(i)].kind;
        model.merge(signatures[static_cast<std::size_t>(i)]);
      }
      gallery_.add(index++, model, person);
    }
  }
  std::vector<GalleryMatch> rank(std::size_t observation) const override {
    return gallery_.rank(signatures_[observation], matching_.strategy, matching_.theta, threads_);
  }

private:
  const std::vector<SkeletonSignature>& signatures_;
  MatchingOptions matching_;
  int threads_;
  Gallery gallery_;
};

// Leave-one-out: the folds' rankings measured together.
ReidEvaluation evaluateLeaveOneOut(const std::vector<PersonObservation>& observations, const std::vector<bool>& usable,
                                   const RankerFactory& factory) {
  const std::vector<int> framesets = observedFramesets(observations);
  if (framesets.size() < 2)
    throw Error("", "re-identification", "gallery", "leave-one-out needs observations of at least 2 frame-sets");
  ReidEvaluation ev;
  std::map<std::string, std::set<int>> members;
  int largest = 0;
  for (int f : framesets) {
    GallerySelection loo;
    loo.leaveOneOut = true;
    const GallerySelection g = loo.forQueries(f, framesets);
    bool anyQuery = false, anyModel = false;
    for (std::size_t i = 0; i < observations.size(); ++i) {
      if (!usable[i]) continue;
      (observations[i].frameset == f ? anyQuery : anyModel) = true;
    }
    if (!anyQuery || !anyModel) continue;
    ReidEvaluation part = evaluateSelection(observations, usable, g, factory);
    largest = std::max(largest, static_cast<int>(part.galleryIdentities.size()));
    ev.galleryFramesets = std::max(ev.galleryFramesets, part.galleryFramesets);
    for (std::size_t k = 0; k < part.galleryIdentities.size(); ++k)
      members[part.galleryIdentities[k]].insert(part.galleryObservations[k].begin(), part.galleryObservations[k].end());
    for (ReidQueryResult& q : part.queries) ev.queries.push_back(std::move(q));
  }
  if (ev.queries.empty())
    throw Error("", "re-identification", "queries", "no frame-set has observations with descriptors and a gallery");
  std::map<std::string, int> index;
  for (const auto& [person, obs] : members) {
    index[person] = static_cast<int>(ev.galleryIdentities.size());
    ev.galleryIdentities.push_back(person);
    ev.galleryObservations.emplace_back(obs.begin(), obs.end());
  }
  std::vector<int> ranks;
  double apSum = 0;
  for (const ReidQueryResult& q : ev.queries) {
    if (q.rank == 0) {
      ++ev.metrics.skippedQueries;
      continue;
    }
    ranks.push_back(q.rank);
    QueryRanking r;
    r.identity = index.at(q.person);
    for (const std::string& t : q.top) r.rankedIdentities.push_back(index.at(t));
    apSum += averagePrecision(r);
  }
  ev.metrics.queries = static_cast<int>(ranks.size());
  ev.metrics.galleryIdentities = largest;
  ev.metrics.cmc = cmcFromRanks(ranks, largest);
  ev.metrics.rank1 = ev.metrics.cmc.rank1();
  ev.metrics.nAuc = ev.metrics.cmc.nAuc();
  ev.metrics.mAP = ranks.empty() ? 0.0 : apSum / static_cast<double>(ranks.size());
  return ev;
}

}  // namespace

ReidEvaluation evaluateReidWith(const std::vector<PersonObservation>& observations, const std::vector<bool>& usable,
                                const GallerySelection& selection, const RankerFactory& factory) {
  if (usable.size() != observations.size())
    throw Error("", "re-identification", "signatures", "one signature per observation expected");
  return selection.leaveOneOut ? evaluateLeaveOneOut(observations, usable, factory)
                               : evaluateSelection(observations, usable, selection, factory);
}

ReidEvaluation evaluateReid(const std::vector<PersonObservation>& observations,
                            const std::vector<SkeletonSignature>& signatures, const GallerySelection& selection,
                            const MatchingOptions& matching, int threads) {
  if (signatures.size() != observations.size())
    throw Error("", "re-identification", "signatures", "one signature per observation expected");
  std::vector<bool> usable(signatures.size());
  for (std::size_t i = 0; i < signatures.size(); ++i) usable[i] = !signatures[i].empty();
  return evaluateReidWith(observations, usable, selection, [&](const GalleryModelsOf& models) {
    return std::make_unique<SignatureRanker>(signatures, models, matching, threads);
  });
}

std::string reidMethodName(const ReidMethod& m) {
  std::string name = std::string(strategyName(m.strategy)) + "-" + std::string(descriptorName(m.descriptor));
  if (isHistogram(m.descriptor)) name += "-" + std::string(distanceName(m.distance));
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name;
}

std::vector<ReidMethodResult> evaluateEveryMethod(const std::vector<PersonObservation>& observations,
                                                  const GallerySelection& gallery, const JointTheta& theta,
                                                  const DescriptorOptions& descriptor, int threads) {
  std::vector<ReidMethodResult> out;
  for (DescriptorKind kind : allDescriptors()) {
    DescriptorOptions d = descriptor;
    d.kind = kind;
    const auto signatures = extractSignatures(observations, d);
    for (MatchingStrategy s : {MatchingStrategy::Spm, MatchingStrategy::Fsm, MatchingStrategy::FsmSameCamera})
      for (DistanceKind dist : allDistances()) {
        if (!distanceApplies(kind, dist)) continue;
        const ReidMethod method{kind, dist, s};
        out.push_back({method, evaluateReid(observations, signatures, gallery, {s, dist, theta}, threads)});
      }
  }
  return out;
}

}  // namespace mvreid
