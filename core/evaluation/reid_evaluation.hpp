#pragma once
// The re-identification experiment of §4.2.2: signatures of every person in every frame-set,
// gallery models from chosen frame-sets (one model per identity: the union of that person's
// views there), every other observation a query, rankings and metrics.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "evaluation/cmc.hpp"
#include "reid/gallery.hpp"
#include "reid/person_observation.hpp"
#include "reid/skeleton_signature.hpp"

namespace mvreid {


struct ReidQueryResult {
  int frameset = 0;
  std::string person;
  int observation = -1;          // index into the observations evaluated
  int rank = 0;                  // 1-based rank of the true identity, 0 if absent from the gallery
  std::vector<std::string> top;  // identities by increasing distance
  std::vector<double> distances;
  std::vector<int> topObservations;  // per entry of `top`: the first observation of its model
};

struct ReidEvaluation {
  ReidMetrics metrics;
  std::vector<std::string> galleryIdentities;
  // Per gallery identity (same order): the observations merged into its model.
  std::vector<std::vector<int>> galleryObservations;
  std::vector<ReidQueryResult> queries;
  int galleryFramesets = 0;
};

struct ReidRunOptions {
  DescriptorOptions descriptor;
  MatchingOptions matching;
  int threads = 2;
};

// Signatures of all observations for one descriptor (computed once, reused across distances
// and strategies).
std::vector<SkeletonSignature> extractSignatures(const std::vector<PersonObservation>& observations,
                                                 const DescriptorOptions& options);

// Which observations form the gallery models: frame-sets for everybody, and/or hand-picked
// frame-sets per person (§4.2.2). An observation is a model view when its frame-set is in
// `all` or in `perPerson[its person]`. Leave-one-out: each frame-set in turn holds the
// queries and every other frame-set the gallery (a person seen again is looked for in all the
// other frame-sets, every observation is a query once).
struct GallerySelection {
  std::vector<int> all;
  std::map<std::string, std::vector<int>> perPerson;
  bool leaveOneOut = false;
  bool contains(int frameset, const std::string& person) const;
  int framesetCount() const;  // leave-one-out: 0 (it depends on the observations)
  // The selection whose queries are the observations of frame-set `query`: for leave-one-out
  // every other frame-set among `framesets`, else this selection itself.
  GallerySelection forQueries(int query, const std::vector<int>& framesets) const;
};

// The frame-sets the observations come from, sorted.
std::vector<int> observedFramesets(const std::vector<PersonObservation>& observations);

inline constexpr const char* kLeaveOneOutGallery = "leave-one-out";

// Parses "0-2,7" (frame-sets for everybody), "p1=0,4;p2=3" (per person, ';'-separated,
// ":" accepted for "=") or "leave-one-out"; throws Error naming `field`. With `available` (the
// dataset's frame-set indices) ranges are clamped to them and a frame-set that does not exist is
// refused.
GallerySelection parseGallerySelection(const std::string& text, const std::string& field = "gallery",
                                       const std::vector<int>* available = nullptr);

// The gallery models: per person, the union of its selected observations' signatures (empty
// signatures skipped); `used` receives the observation indices merged into each model.
std::map<std::string, SkeletonSignature> galleryModels(const std::vector<PersonObservation>& observations,
                                                       const std::vector<SkeletonSignature>& signatures,
                                                       const GallerySelection& selection,
                                                       std::map<std::string, std::vector<int>>* used = nullptr);

// Gallery = the selected observations, merged per person; queries = every observation of a
// frame-set not in the gallery selection of anybody (a frame-set that supplies a model is
// never a query). Throws Error if the gallery or the query set is empty.
// Leave-one-out: one such evaluation per frame-set (its observations the queries, the others'
// the gallery), the queries of all of them ranked and measured together (N of the CMC = the
// largest gallery); galleryIdentities and galleryObservations are then the union over the
// folds, galleryFramesets the frame-sets of a fold's gallery.
ReidEvaluation evaluateReid(const std::vector<PersonObservation>& observations,
                            const std::vector<SkeletonSignature>& signatures, const GallerySelection& gallery,
                            const MatchingOptions& matching, int threads = 2);
inline ReidEvaluation evaluateReid(const std::vector<PersonObservation>& observations,
                                   const std::vector<SkeletonSignature>& signatures,
                                   const std::vector<int>& galleryFramesets, const MatchingOptions& matching,
                                   int threads = 2) {
  return evaluateReid(observations, signatures, GallerySelection{galleryFramesets, {}}, matching, threads);
}

// What ranks the gallery of one evaluation for every query observation, whatever describes and
// compares them (signatures and a distance, vectors and a learned metric): made from the models
// (per person in name order, the observation indices of its model; model k is identity k of the
// matches it returns).
class GalleryRanker {
public:
  virtual ~GalleryRanker() = default;
  virtual std::vector<GalleryMatch> rank(std::size_t observation) const = 0;
};
using GalleryModelsOf = std::map<std::string, std::vector<int>>;
using RankerFactory = std::function<std::unique_ptr<GalleryRanker>(const GalleryModelsOf& models)>;

// evaluateReid with another ranker: `usable` says which observations have descriptors (the others
// are neither queries nor in a model).
ReidEvaluation evaluateReidWith(const std::vector<PersonObservation>& observations, const std::vector<bool>& usable,
                                const GallerySelection& gallery, const RankerFactory& ranker);

// One re-identification method of Table 4.2: a descriptor, a distance and a strategy.
struct ReidMethod {
  DescriptorKind descriptor = DescriptorKind::HistRgb;
  DistanceKind distance = DistanceKind::Correlation;
  MatchingStrategy strategy = MatchingStrategy::Spm;
};
// "SPM-HIST-RGB-CORRELATION", "FSM-SIFT" (SIFT and SURF have one distance, not named).
std::string reidMethodName(const ReidMethod& method);

struct ReidMethodResult {
  ReidMethod method;
  ReidEvaluation evaluation;
};

// Every descriptor x strategy (SPM, FSM, FSM same camera) x the distances that apply, in
// Table 4.2's order (descriptor, then strategy, then distance); each descriptor's signatures are
// extracted once. `descriptor` gives the bins and keypoint options; its kind is ignored.
std::vector<ReidMethodResult> evaluateEveryMethod(const std::vector<PersonObservation>& observations,
                                                  const GallerySelection& gallery, const JointTheta& theta,
                                                  const DescriptorOptions& descriptor = {}, int threads = 2);

}  // namespace mvreid
