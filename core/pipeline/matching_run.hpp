#pragma once
// The re-identification run of §4.2.2 on a dataset, the one entry point of `mvreid reid` and the
// studio's Matching panel (as fuseDataset is of fusion): the observations (the annotated
// skeletons, or a fusion run's people sampled as PersonSamplingOptions say), each chosen
// descriptor's signatures, the gallery models, every query ranked and measured (CMC, rank-1,
// nAUC, mAP), and for the studio the per-joint split of each query's first distances. Its options
// are declared once (matching_run_options.hpp).

#include <string>
#include <vector>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "features/descriptor.hpp"
#include "fusion/fusion_result.hpp"
#include "pipeline/matching_run_options.hpp"
#include "reid/person_sampling.hpp"
#include "evaluation/reid_evaluation.hpp"
#include "reid/signature_matching.hpp"
#include "util/progress.hpp"

namespace mvreid {

// What is matched: the annotated skeletons of `annotations`, or `fused`'s people (identified by
// fusion/fused_person_identity.hpp's rule against `annotations`, which may then be null).
struct MatchingSource {
  const Dataset* dataset = nullptr;
  const Annotations* annotations = nullptr;
  std::string annotationsFile;  // where they were read from, for the description
  const FusionResults* fused = nullptr;
  std::string fusedFile;
};

struct MatchingMethodRun {
  ReidMethod method;
  ReidEvaluation evaluation;
  // With MatchingRunOptions::breakdowns: per query (evaluation.queries order), its first distances.
  std::vector<std::vector<DistanceBreakdown>> breakdowns;
};

struct MatchingRun {
  std::vector<PersonObservation> observations;  // what ReidQueryResult::observation indexes
  int unidentified = 0;                         // fused people nobody is (not matched)
  JointTheta theta{};
  // How the observations were made, as a user reads it.
  std::string jointsSource;  // "ground-truth annotations (...)", "fused results (...)"
  std::string sampled;       // where the descriptors are taken
  std::string background;    // the person masks' empty scene, "" without
  std::vector<MatchingMethodRun> methods;  // the chosen descriptors in order, or Table 4.2's
};

MatchingRun matchDataset(const MatchingSource& source, const MatchingRunOptions& options, const Progress& progress = {});

}  // namespace mvreid
