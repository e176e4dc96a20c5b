#pragma once
// Pose evaluation of fusion results against a dataset's annotations (§4.2.1): fused people are
// the annotated people their reprojections lie nearest to however they face
// (fusion/fused_person_identity.hpp's rule, each left/right pair of joints in its nearer pairing:
// skeleton/skeleton_distance.hpp), then every matched view is one picture for the single-camera
// best detection, for each results file's method, and for MRE's reprojection error. A matched
// person whose skeleton is nearer its annotations with left and right exchanged as a whole (it
// faces backwards) is counted as mirrored, with its error as fused and as if unmirrored.

#include <limits>
#include <string>
#include <vector>

#include "dataset/annotations.hpp"
#include "geometry/camera.hpp"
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

// One annotated person of one frame-set and the fused person matched to it.
struct MatchedPersonEvaluation {
  int frameset = 0;
  std::string person;  // the annotated person
  int fused = 0;       // the fused person's index in the frame-set
  // Mean joint distance over the annotated views (pixels): left and right in their nearer
  // pairing (the match's cost), as fused, and with the fused skeleton mirrored.
  double distancePx = 0.0, asFusedPx = 0.0, mirroredPx = 0.0;
  bool mirrored = false;  // nearer its annotations with left and right exchanged as a whole
  int views = 0;          // annotated views compared
  // With a rig: the mean 3D distance (metres) of its joints to the annotations triangulated from
  // two or more views, as fused and with left and right in their nearer pairing, over `joints3d`
  // joints (NaN without any).
  double jointErrorM = std::numeric_limits<double>::quiet_NaN();
  double sideFreeJointErrorM = std::numeric_limits<double>::quiet_NaN();
  int joints3d = 0;
};

// How one results file's people compare with the annotated ones.
struct PeopleEvaluation {
  std::string series;  // fusionSeriesNames' name of the results file
  int annotated = 0;   // (frame-set, person) pairs annotated in a frame-set of the results
  int matched = 0;     // of them, matched to a fused person
  int mirrored = 0;    // of the matched, mirrored
  // Mean eq. 4.1 over the mirrored people's pictures as fused and with their skeletons mirrored
  // back (NaN without a mirrored person).
  double mirroredErrorPx = std::numeric_limits<double>::quiet_NaN();
  double unmirroredErrorPx = std::numeric_limits<double>::quiet_NaN();
  // With a rig: the matched people's mean 3D joint error (metres) over all their triangulated
  // joints, as fused and with left and right in their nearer pairing (NaN without any).
  double jointErrorM = std::numeric_limits<double>::quiet_NaN();
  double sideFreeJointErrorM = std::numeric_limits<double>::quiet_NaN();
  std::vector<MatchedPersonEvaluation> people;  // the matched, in frame-set order
};

struct FusionEvaluation {
  PoseEvaluation evaluation;
  int annotatedPeople = 0;  // (frame-set, person) pairs annotated in a frame-set present in the results
  int matchedPeople = 0;    // of those, matched by the first results file
  std::vector<PeopleEvaluation> people;  // per results file, in their order
};

// The single-camera series comes from the first results file's best detections; the
// reprojection error series from the first MRE results file. With `rig` (the dataset's), the 3D
// joint errors against the annotations triangulated with it too.
FusionEvaluation evaluateFusionResults(const Annotations& truth, const std::vector<FusionResults>& results,
                                       const FusionEvaluationOptions& options = {}, const Rig* rig = nullptr);

// [{"series", "annotated", "matched", "mirrored", "mirrored_error_px": {"as_fused", "unmirrored"},
//   "joint_error_m": {"as_fused", "side_free"}, "persons": [{"frameset", "person", "fused",
//   "mirrored", "views", "distance_px", "as_fused_px", "mirrored_px", "joints_3d",
//   "joint_error_m": {"as_fused", "side_free"}}]}], one entry per results file.
Json peopleEvaluationToJson(const std::vector<PeopleEvaluation>& people);
// A fixed-width table for the terminal: per results file the people matched and mirrored.
std::string peopleEvaluationTable(const std::vector<PeopleEvaluation>& people);

}  // namespace mvreid
