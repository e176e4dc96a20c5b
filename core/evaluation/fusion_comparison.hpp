#pragma once
// Two fusion runs of one recording side by side, per frame-set. Without ground truth: the people
// each run found, their mean reprojection error and implausible people (fusion_summary), and
// how far apart the runs put the same person (3D joints, people paired greedily). With the
// annotations: each run's mean pose error (eq. 4.1) over the frame-set's pictures, the
// single-camera best detection's, and the per-picture series of both runs (Figs. 4.3/4.4 for
// any pair), exactly as `mvreid eval-pose --results A B` evaluates them.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dataset/annotations.hpp"
#include "evaluation/pose_evaluation.hpp"
#include "evaluation/fusion_evaluation.hpp"
#include "fusion/fusion_result.hpp"
#include "fusion/fusion_summary.hpp"

namespace mvreid {

struct FusionComparisonOptions {
  FusionEvaluationOptions evaluation;
  // People of the two runs are the same person when their mean 3D joint distance is below this.
  double maxPairDistanceMetres = 0.5;
};

struct FrameSetComparison {
  int frameset = 0;
  std::array<std::optional<FrameSetFusionSummary>, 2> run;  // nullopt: that run lacks the frame-set
  int paired = 0;                          // people of run 0 paired with one of run 1
  std::optional<double> pairDistanceMetres;  // mean 3D joint distance of the paired people
  // With annotations, over the frame-set's pictures: each run's mean eq. 4.1 and the first
  // run's single-camera best detection's.
  std::array<std::optional<double>, 2> poseErrorPx;
  std::optional<double> singleCameraPx;

  // Run 1's mean pose error minus run 0's (negative: run 1 is closer to the annotations).
  std::optional<double> poseErrorChangePx() const;
};

struct FusionComparison {
  std::array<std::string, 2> names;  // series names (fusionSeriesNames of the pair)
  std::array<FusionResultsSummary, 2> summaries;
  std::vector<FrameSetComparison> framesets;  // every frame-set of either run, by index
  std::optional<PoseEvaluationReport> report;  // with annotations that match some person

  const FrameSetComparison* find(int frameset) const;
};

FusionComparison compareFusionResults(const FusionResults& first, const FusionResults& second,
                                      const Annotations* truth = nullptr, const FusionComparisonOptions& options = {});

// Per frame-set mean of one of the report's per-picture series (NaN entries skipped; frame-sets
// without a finite value absent).
std::map<int, double> frameSetMeans(const PoseEvaluationReport& report, const std::vector<double>& series);
// The series of `name` in the report, or nullptr.
const std::vector<double>* perPictureSeries(const PoseEvaluationReport& report, const std::string& name);

// Mean distance over the joints valid in both (metres); nullopt without a common joint.
std::optional<double> meanJointDistance(const Skeleton3D& a, const Skeleton3D& b);

// Median distance over the joints valid in both (metres); nullopt without a common joint. A limb
// or two put on the wrong place move it little, so it says whether two skeletons are the same
// person in the same pose where the mean mixes that with how far the wrong limbs are.
std::optional<double> medianJointDistance(const Skeleton3D& a, const Skeleton3D& b);

// A run against a reference run of the same recording, e.g. the parts detector's fusion against
// the fusion of another tool's detections (`mvreid eval-pose --reference`): per frame-set of the
// reference, its people and the run's paired greedily by ascending median joint distance.
struct ReferenceComparisonOptions {
  // A person of the run is a reference person when their median joint distance is at most this.
  // 0.15 m: a quarter of a trunk's length, past the 0.05-0.1 m at which two detectors place the
  // same joints (different joint definitions, box centres) and short of a person with left and
  // right exchanged (about 0.3 m) or limbs on the wrong place.
  double maxDistanceMetres = 0.15;
};

struct FrameSetReferenceComparison {
  int frameset = 0;
  int people = 0;           // the run's (0 when the run lacks the frame-set)
  int referencePeople = 0;
  // Per reference person: the median joint distance of the run's nearest person, paired or
  // not; nullopt when the run has nobody with a joint in common.
  std::vector<std::optional<double>> nearestMetres;
  int matched = 0;  // reference people paired with a person of the run within the distance
  int others() const { return people - matched; }  // the run's people who are nobody of the reference
  // Every reference person found, and nobody else.
  bool right() const { return matched == referencePeople && people == matched; }
};

struct ReferenceComparison {
  std::vector<FrameSetReferenceComparison> framesets;  // the reference's frame-sets, by index
  int right() const;  // frame-sets where right()
  const FrameSetReferenceComparison* find(int frameset) const;
};

ReferenceComparison compareWithReference(const FusionResults& run, const FusionResults& reference,
                                         const ReferenceComparisonOptions& options = {});

// One row per frame-set: frameset, people, reference_people, matched, others, right (0/1) and
// the nearest person's median distance to each reference person (nearest_m, ';'-separated).
std::string referenceComparisonCsv(const ReferenceComparison& comparison);

// One row per frame-set: frameset, each run's people, reprojection error, implausible people,
// the paired people and their distance, and with annotations the pose errors and their change.
std::string fusionComparisonCsv(const FusionComparison& comparison);

}  // namespace mvreid
