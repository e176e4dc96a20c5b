#pragma once
// Fusion of one person's 2D pose candidates from n calibrated views into a 3D skeleton and its
// reprojection (§2.3): best detections, parts-cluster centroids (eq. 2.18) and minimisation of
// reprojection error (MRE), with two options beyond the method: flip-aware (every candidate
// also enters with left and right exchanged, since the detector cannot tell front from back)
// and robust (a view whose error dominates is dropped when at least three views are used).

#include <atomic>
#include <vector>

#include "fusion/fused_pose.hpp"
#include "fusion/mre_search.hpp"
#include "geometry/camera.hpp"
#include "pose/pose_candidate.hpp"
#include "util/json_file.hpp"

namespace mvreid {

struct FusionOptions {
  FusionMethod method = FusionMethod::MinimumReprojectionError;
  int k = 10;              // candidates per view considered, best score first (<= 0: all)
  bool flipAware = false;  // best and MRE: also try every candidate mirrored
  bool robust = false;     // drop one dominating view (>= 3 views)
  // A view dominates when its mean joint error exceeds robustRatio times the median of the other
  // views' and robustMinErrorPx.
  double robustRatio = 3.0;
  double robustMinErrorPx = 5.0;
  // Per joint seen in >= 3 views: leave out the one view that dominates that joint's error (same
  // ratio and minimum as above), e.g. an ankle the detector put on the knee of a person whose
  // legs leave the image. The view still counts for the other joints.
  bool robustJoints = false;
  // Auto: the exact search while its space is small (kAutoExactTuples), the fast one beyond.
  MreSearchMode search = MreSearchMode::Auto;
  int searchThreads = 2;  // threads of a large search; the result does not depend on them
  // When set, a long MRE search stops with Cancelled (runs pass their Progress::cancel).
  const std::atomic<bool>* cancel = nullptr;
};

Json fusionOptionsToJson(const FusionOptions& options);

// The index of the highest-scoring candidate (the first on ties), -1 if there is none.
int bestCandidateIndex(const ViewCandidates& candidates);
// The first k candidates by score (stable: equal scores keep their order); k <= 0 keeps all.
ViewCandidates topCandidates(const ViewCandidates& candidates, int k);

// Eq. 2.18: per joint the mean over the candidates where the joint is valid.
Skeleton2D clusterCentroid(const ViewCandidates& candidates);

// `candidates` has one entry per rig camera (empty for a view where the person is not seen).
FusedPose fuseBestDetections(const Rig& rig, const std::vector<ViewCandidates>& candidates, bool flipAware = false);
FusedPose fuseClusterCentroids(const Rig& rig, const std::vector<ViewCandidates>& candidates, int k = 0);
FusedPose fuseMinimumReprojectionError(const Rig& rig, const std::vector<ViewCandidates>& candidates, int k = 0,
                                       bool flipAware = false, MreSearchMode search = MreSearchMode::Pruned,
                                       int searchThreads = 1, const std::atomic<bool>* cancel = nullptr);

// The method of `options`, then the robust step if asked for. Throws Error when `candidates`
// does not have one entry per camera.
FusedPose fusePose(const Rig& rig, const std::vector<ViewCandidates>& candidates, const FusionOptions& options = {});

}  // namespace mvreid
