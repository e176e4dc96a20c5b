#pragma once
// The simulated detector, for datasets without a detector model: k candidates per person and
// view scattered around the ground-truth 2D joints (annotations) with pixel noise, left/right
// swaps and outliers, scores decreasing. It is always called "simulated" in outputs.

#include <cstdint>
#include <string>

#include "dataset/annotations.hpp"
#include "options/option_set.hpp"
#include "pose/pose_candidate.hpp"

namespace mvreid {

inline constexpr const char* kSimulatedDetectorName = "simulated";

struct SimulatedDetectorOptions {
  int k = 10;                       // candidates per person and view
  double noisePixels = 4.0;         // standard deviation of the per-joint Gaussian noise
  double swapProbability = 0.1;     // chance a candidate has left and right exchanged
  double outlierProbability = 0.05; // chance per joint of a gross error
  double outlierPixels = 60.0;      // outlier displacement radius (uniform in a disc)
  std::uint64_t seed = 1;
  bool operator==(const SimulatedDetectorOptions&) const = default;
};

Json simulatedDetectorOptionsToJson(const SimulatedDetectorOptions& options);

// The options a user sets (noise, swaps, outliers, seed; k is the fusion's), declared once.
const OptionSet<SimulatedDetectorOptions>& simulatedDetectorOptionSet();

// Throws Error naming the command-line option (--noise, --swap, --outlier) for options no
// simulation can use: a negative or non-finite noise, probabilities outside [0, 1]. k is the
// caller's (a fusion run takes its own).
void checkSimulatedDetectorOptions(const SimulatedDetectorOptions& options);

// Candidates for one person in one view from its ground-truth skeleton (invalid joints stay
// invalid). Candidate i: every joint moved by isotropic Gaussian noise (sigma = noisePixels per
// axis), with probability outlierProbability per joint replaced by a displacement of
// 0.5..1 x outlierPixels in a random direction, and with probability swapProbability the whole
// candidate mirrored left/right. Scores fall with i: 1 - 0.05 i - u, u in [0, 0.02).
// Deterministic for (options.seed, stream): the same stream key gives the same output.
ViewCandidates simulateCandidates(const Skeleton2D& truth, const SimulatedDetectorOptions& options,
                                  std::uint64_t stream);

// The stream key of (frameset, camera, person), so every view is reproducible on its own.
std::uint64_t simulatedStreamKey(int frameset, const std::string& camera, const std::string& person);

struct PersonCandidates {
  std::string person;
  ViewCandidates candidates;  // k of them, best score first
};

// Candidates of every person annotated in one view of a frame-set (annotation order).
// Deterministic per (seed, frameset, camera, person), independent of call order.
std::vector<PersonCandidates> simulateViewCandidatesByPerson(const Annotations& truth, int frameset,
                                                             const std::string& camera,
                                                             const SimulatedDetectorOptions& options);

// The same candidates merged into one list, best score first (as a detector reports them).
ViewCandidates simulateViewCandidates(const Annotations& truth, int frameset, const std::string& camera,
                                      const SimulatedDetectorOptions& options);

}  // namespace mvreid
