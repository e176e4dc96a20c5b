#pragma once
// The simulated detector, for datasets without a detector model: k candidates per person and
// view scattered around the ground-truth 2D joints (annotations) with pixel noise, left/right
// swaps and outliers, scores decreasing. It is always called "simulated" in outputs.

#include <cstdint>
#include <string>

#include "dataset/annotations.hpp"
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
};

Json simulatedDetectorOptionsToJson(const SimulatedDetectorOptions& options);

// Candidates for one person in one view from its ground-truth skeleton (invalid joints stay
// invalid). Deterministic for (options.seed, stream): the same stream key gives the same output.
ViewCandidates simulateCandidates(const Skeleton2D& truth, const SimulatedDetectorOptions& options,
                                  std::uint64_t stream);

// Candidates of every person annotated in one view of a frame-set, best score first; the
// candidates of person p come in slots of k, and scores fall with rank inside each person.
// Deterministic per (seed, frameset, camera, person), independent of call order.
ViewCandidates simulateViewCandidates(const Annotations& truth, int frameset, const std::string& camera,
                                      const SimulatedDetectorOptions& options);

}  // namespace mvreid
