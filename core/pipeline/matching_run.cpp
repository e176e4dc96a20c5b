#include "pipeline/matching_run.hpp"

#include <algorithm>
#include <map>

#include "reid/dataset_observations.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

// The distance each chosen descriptor is matched with.
DistanceKind distanceFor(DescriptorKind kind, const std::optional<DistanceKind>& distance) {
  return distance && distanceApplies(kind, *distance) ? *distance : defaultDistance(kind);
}


// The gallery, every frame-set and person it names being the dataset's.
GallerySelection gallerySelection(const Dataset& dataset, const std::string& text) {
  const std::vector<int> framesets = frameSetIndices(dataset);
  GallerySelection gallery = parseGallerySelection(text, "gallery", &framesets);
  std::vector<int> named = gallery.all;
  for (const auto& [person, list] : gallery.perPerson) {
    if (!dataset.findPerson(person))
      throw Error(dataset.folder.string(), "person \"" + person + "\"", "gallery", "no such person in the dataset");
    named.insert(named.end(), list.begin(), list.end());
  }
  for (int f : named)
    if (!dataset.findFrameSet(f))
      throw Error(dataset.folder.string(), "frame-set " + std::to_string(f), "gallery", "no such frame-set in the dataset");
  return gallery;
}

// Per query, the per-joint split of its first `k` distances against the models it was ranked by.
std::vector<std::vector<DistanceBreakdown>> breakdownsOf(const std::vector<PersonObservation>& observations,
                                                         const std::vector<SkeletonSignature>& signatures,
                                                         const GallerySelection& gallery, const ReidEvaluation& ev,
                                                         const MatchingOptions& matching, int k) {
  const std::vector<int> framesets = observedFramesets(observations);
  std::map<int, std::map<std::string, SkeletonSignature>> modelsFor;  // per query frame-set (leave-one-out)
  std::vector<std::vector<DistanceBreakdown>> out;
  for (const ReidQueryResult& q : ev.queries) {
    if (!modelsFor.count(q.frameset))
      modelsFor[q.frameset] = galleryModels(observations, signatures, gallery.forQueries(q.frameset, framesets));
    const auto& models = modelsFor.at(q.frameset);
    std::vector<DistanceBreakdown> top;
    for (std::size_t i = 0; i < q.top.size() && i < static_cast<std::size_t>(k); ++i)
      top.push_back(signatureDistanceBreakdown(signatures[static_cast<std::size_t>(q.observation)], models.at(q.top[i]), matching));
    out.push_back(std::move(top));
  }
  return out;
}

}  // namespace

MatchingRun matchDataset(const MatchingSource& source, const MatchingRunOptions& o, const Progress& progress) {
  checkMatchingRunOptions(o);
  const Dataset& dataset = *source.dataset;
  const GallerySelection gallery = gallerySelection(dataset, o.gallery);
  MatchingRun run;
  if (source.fused) {
    FusedObservations fused = observationsFromFusion(dataset, *source.fused, source.annotations, o.sampling, progress);
    run.observations = std::move(fused.observations);
    run.unidentified = fused.unidentified;
    run.background = fused.background;
    run.jointsSource = "fused results (" + source.fusedFile + ", method " +
                       std::string(fusionMethodName(source.fused->options.method)) + ", detector " +
                       source.fused->detector + ", reprojected joints)";
    run.sampled = o.sampling.placement == PatchPlacement::BodyParts
                      ? "each joint's part of the 3D body, on the person's pixels"
                      : std::string("squares at the reprojected joints") + (o.sampling.maskSquares ? ", on the person's pixels" : "");
    if (o.sampling.leaveOutOccluded) run.sampled += ", joints hidden by others left out";
  } else {
    if (!source.annotations) throw Error("", "", "annotations", "no annotated skeletons to match");
    run.observations = observationsFromSkeletons(dataset, skeletonsFromAnnotations(*source.annotations));
    run.jointsSource = "ground-truth annotations (" + source.annotationsFile + ", visible joints)";
    run.sampled = "squares at the annotated joints (no 3D skeletons)";
  }
  run.theta = parseTheta(o.theta, "theta");
  DescriptorOptions descriptor;
  descriptor.histogramBins = o.bins;
  descriptor.keypoints.patchFraction = o.patchFraction;
  if (o.allMethods) {
    for (ReidMethodResult& r : evaluateEveryMethod(run.observations, gallery, run.theta, descriptor, o.threads))
      run.methods.push_back({r.method, std::move(r.evaluation), {}});
    return run;
  }
  for (DescriptorKind kind : o.descriptors) {
    progress.throwIfCancelled();
    descriptor.kind = kind;
    const MatchingOptions matching{o.strategy, distanceFor(kind, o.distance), run.theta};
    const std::vector<SkeletonSignature> signatures = extractSignatures(run.observations, descriptor);
    MatchingMethodRun m;
    m.method = {kind, matching.distance, matching.strategy};
    m.evaluation = evaluateReid(run.observations, signatures, gallery, matching, o.threads);
    if (o.breakdowns > 0) m.breakdowns = breakdownsOf(run.observations, signatures, gallery, m.evaluation, matching, o.breakdowns);
    run.methods.push_back(std::move(m));
  }
  return run;
}

}  // namespace mvreid
