#pragma once
// The options of a matching run and their one declaration (matchingRunOptionSet): `mvreid reid`'s
// flags and the studio's Matching panel (its sampling form and saved settings) come from it.

#include <optional>
#include <string>
#include <vector>

#include "features/descriptor.hpp"
#include "options/option_set.hpp"
#include "reid/person_sampling.hpp"
#include "reid/signature_matching.hpp"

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
OptionSet<MatchingRunOptions>& matchingRunOptionSet();

// The descriptors a run computes: the chosen ones, or every one with allMethods.
std::vector<DescriptorKind> descriptorsOf(const MatchingRunOptions& options);

// Throws Error naming the option for options no run can use (before any input is read): a value
// outside its declaration, and the rules between options (a distance for the descriptors chosen).
void checkMatchingRunOptions(const MatchingRunOptions& options);

}  // namespace mvreid
