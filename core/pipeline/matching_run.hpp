#pragma once
// The re-identification run of §4.2.2 on a dataset, the one entry point of `mvreid reid` and the
// studio's Matching panel (as fuseDataset is of fusion): the observations (the annotated
// skeletons, or a fusion run's people sampled as PersonSamplingOptions say), each chosen
// descriptor's signatures, the gallery models, every query ranked and measured (CMC, rank-1,
// nAUC, mAP), and for the studio the per-joint split of each query's first distances. Its options
// are declared once (matchingRunOptionSet): the command line's flags, the panel's form and its
// settings come from there.

#include <string>
#include <vector>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "features/descriptor.hpp"
#include "fusion/fusion_result.hpp"
#include "reid/person_sampling.hpp"
#include "evaluation/reid_evaluation.hpp"
#include "reid/signature_matching.hpp"
#include "util/progress.hpp"

namespace mvreid {

struct MatchingRunOptions {
  std::vector<DescriptorKind> descriptors = {DescriptorKind::HistRgb};
  // Unset: each descriptor's default (correlation for histograms, euclidean for SIFT/SURF); set:
  // for every chosen descriptor it applies to, the others keeping their default.
  std::optional<DistanceKind> distance;
  MatchingStrategy strategy = MatchingStrategy::Spm;
  // Every descriptor, strategy and distance that applies instead (Table 4.2).
  bool allMethods = false;
  std::string gallery;            // parseGallerySelection's syntax: "0-2,7", "p1=0;p2=3", "leave-one-out"
  std::string theta = "default";  // parseTheta's: 14 values, 7 per joint group, or "default" (Table 4.1)
  int bins = 0;                   // histogram bins per dimension (0: the descriptor's default)
  double patchFraction = KeypointOptions{}.patchFraction;
  PersonSamplingOptions sampling;  // how a fusion run's people are sampled
  int threads = 2;
  // Per query, the per-joint split of its first this many distances (the studio's browser).
  int breakdowns = 0;
};

// Every option of a matching run, declared once. Mutable only so that a test can declare one more.
// OptionSet<MatchingRunOptions>& matchingRunOptionSet();

// Throws Error naming the option for options no run can use (before any input is read).
void checkMatchingRunOptions(const MatchingRunOptions& options);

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
