#pragma once
// Pose evaluation of fusion results against a dataset's annotations (§4.2.1): fused people are
// the annotated people their reprojections lie nearest to (fusion/fused_person_identity.hpp's
// rule), then every matched view is one picture for the single-camera best detection, for each
// results file's method, and for MRE's reprojection error.

#include <string>
#include <vector>

#include "dataset/annotations.hpp"
#include "evaluation/pose_evaluation.hpp"
#include "fusion/fused_person_identity.hpp"
#include "fusion/fusion_result.hpp"

namespace mvreid {

inline constexpr const char* kSingleCameraSeries = "single_camera_best";

struct FusionEvaluationOptions {
  FusedIdentityOptions identity;  // which annotated person a fused person is
};

// Name of a results file's series: the method, "+flip" / "+robust" for the options, "+floor"
// for a run fused again on its floor.
std::string fusionSeriesName(const FusionResults& results);
// The series names of results files compared side by side: fusionSeriesName, made unique by
// " (2)", " (3)" ... where runs share it (e.g. MRE on two detectors), so no series merges.
std::vector<std::string> fusionSeriesNames(const std::vector<FusionResults>& results);

struct FusionEvaluation {
  PoseEvaluation evaluation;
  int annotatedPeople = 0;  // (frame-set, person) pairs annotated in a frame-set present in the results
  int matchedPeople = 0;    // of those, matched by the first results file
};

// The single-camera series comes from the first results file's best detections; the
// reprojection error series from the first MRE results file.
FusionEvaluation evaluateFusionResults(const Annotations& truth, const std::vector<FusionResults>& results,
                                       const FusionEvaluationOptions& options = {});

}  // namespace mvreid
