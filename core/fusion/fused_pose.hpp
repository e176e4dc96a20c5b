#pragma once
// The result of fusing one person's 2D candidates from n views into a 3D skeleton (§2.3):
// the 3D joints, their reprojection into every view and the errors the fusion methods use.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fusion/mre_search.hpp"
#include "geometry/camera.hpp"
#include "skeleton/skeleton.hpp"

namespace mvreid {

enum class FusionMethod { BestDetections, ClusterCentroids, MinimumReprojectionError };

// "best", "centroid", "mre".
std::string_view fusionMethodName(FusionMethod method);
// Parses a method name; throws Error naming `field` for anything else.
FusionMethod fusionMethodFromName(std::string_view name, const std::string& field = "method");

// Which 2D input a view contributed.
struct CandidateChoice {
  int index = -1;         // candidate index in the view's ViewCandidates; -1 = none
  bool mirrored = false;  // the candidate entered with left and right exchanged (flip-aware)
  bool centroid = false;  // the view contributed its parts-cluster centroid (eq. 2.18)
};

struct FusedPose {
  FusionMethod method = FusionMethod::MinimumReprojectionError;
  Skeleton3D skeleton;                 // world coordinates of the rig
  std::vector<Skeleton2D> observed;    // per view: the 2D skeleton that entered triangulation
  std::vector<Skeleton2D> reprojected; // per view: the 3D joints projected (distortion applied)
  // Per view and joint: |reprojected - observed| in pixels of the original image; NaN where the
  // view did not observe the joint or the joint could not be triangulated.
  std::vector<PerJoint<double>> errorPx;
  std::vector<double> viewErrorPx;     // per view: sum of its joint errors (views used only)
  PerJoint<double> jointErrorPx{};     // per joint: sum over the views used
  double totalErrorPx = 0.0;           // sum over views used and joints: the MRE objective
  std::vector<CandidateChoice> chosen; // per view
  std::vector<bool> viewUsed;          // views whose observations entered triangulation
  // Per view: observations of a used view left out of triangulation (robust joints); empty = none.
  std::vector<PerJoint<bool>> excluded;
  std::size_t tuplesEvaluated = 0;     // MRE: candidate n-tuples whose error was computed
  std::size_t tuplesTotal = 0;         // MRE: size of the search space
  // MRE: the search that ran (exact or fast), whether its tuple is proven to have the smallest
  // error and, when not, how far above the proven lower bound its error may be.
  MreSearchMode search = MreSearchMode::Pruned;
  bool searchCertified = true;
  double searchGapPx = 0.0;

  std::size_t viewCount() const { return observed.size(); }
  int usedViewCount() const;
  // Mean reprojection error per observed joint over the views used (0 if none).
  double meanErrorPx() const;
  // Whether observation (v, j) entered triangulation: a used view, observed, not excluded.
  bool triangulates(std::size_t view, int joint) const;
};

// Triangulates each joint from the views that observe it (at least two, among `use`), with the
// project's n-view triangulation on undistorted unit rays, each weighted by the joint's
// confidence (1 for detectors without one), and reprojects into every view.
// `observed` has one skeleton per rig camera (all joints invalid for a view without input);
// `use` (empty = all) selects the views that enter triangulation, the others are only measured.
FusedPose triangulateSkeletons(const Rig& rig, const std::vector<Skeleton2D>& observed,
                               const std::vector<bool>& use = {});
// The same with some (view, joint) observations left out of triangulation (`excluded[v][j]`,
// empty = none); they are still measured against the triangulated joint.
FusedPose triangulateSkeletons(const Rig& rig, const std::vector<Skeleton2D>& observed, const std::vector<bool>& use,
                               const std::vector<PerJoint<bool>>& excluded);

// Projects `pose.skeleton` into every view (distortion applied; a joint behind a camera is not
// valid there) and measures it against the observations: errorPx of every observed joint,
// viewErrorPx per view, jointErrorPx and totalErrorPx over the views used. For a skeleton that
// changed after triangulation (tracking's filters and priors).
void reprojectPose(const Rig& rig, FusedPose& pose);

// The same fusion with left and right exchanged: the 3D skeleton's joints, every view's
// observations, reprojections, errors and exclusions, and each chosen candidate's `mirrored`.
// Its reprojection error is the same (with a flip-aware search, the whole tuple mirrored is a
// tie): which of the two is the person's right side the views alone cannot say.
FusedPose mirroredFusedPose(const FusedPose& pose);

}  // namespace mvreid
