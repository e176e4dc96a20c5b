#pragma once
// Finding a rig's extrinsics from the people in the scene, for cameras with known intrinsics:
// every pair of cameras' relative pose from the joints both see (the essential matrix by the
// five-point solver in RANSAC, calibration_solvers.hpp), chained from the first camera over the
// spanning tree of the pairs with the most inliers (each new camera's distance set by the joints
// it shares with the cameras already placed), then the bundle adjustment (rig_refinement.hpp);
// the scale from a person's height or a bone's length. The first camera's frame is the world.

#include <optional>
#include <string>
#include <vector>

#include "calibration_refinement/joint_tracks.hpp"
#include "calibration_refinement/rig_refinement.hpp"
#include "geometry/camera.hpp"

namespace mvreid {

// What sets the scale: the median over the people of their height (peopleHeights) or of one
// bone's length, in metres.
struct PeopleScale {
  std::optional<double> personHeight;
  std::optional<int> bone;  // index into skeletonBones()
  double boneLength = 0;
};

struct RigFromPeopleOptions {
  double ransacThresholdPx = 3.0;  // the five-point RANSAC's inlier distance (pixels, at the mean focal length)
  double confidence = 0.999;
  int minPairInliers = 30;  // a pair with fewer is no edge of the spanning tree
  PeopleScale scale;
  RigRefinementOptions refinement;  // the bundle adjustment after the chaining (its world is the first camera's)
};

// Throws Error naming the option for values no search can use, and for a scale neither by a
// height nor by a bone ("person-height").
void checkRigFromPeopleOptions(const RigFromPeopleOptions& options);

struct CameraPairReport {
  std::size_t first = 0, second = 0;  // rig indices
  int correspondences = 0;
  int inliers = 0;
  bool tree = false;  // an edge of the spanning tree
  std::string problem;  // why the pair gave no pose ("" when it did)
};

struct PeopleHeight {
  int people = 0;          // people with the joints the measure needs
  double median = 0;
  double p10 = 0, p90 = 0;
};

struct RigFromPeople {
  Rig chained;  // the spanning tree's rig, before the bundle adjustment, in metres
  Rig rig;      // the result, in metres, first camera's world
  std::vector<CameraPairReport> pairs;
  std::vector<std::size_t> order;  // cameras in the order they were placed
  PeopleHeight measured;           // the measure the scale came from, in metres once scaled
  double metresPerUnit = 1.0;      // the scale applied (the first camera pair's baseline is the unit)
  RigRefinement refinement;        // the bundle adjustment's report (before = the chained rig)
};

// `intrinsics`: the cameras with their intrinsics (extrinsics ignored). Throws Error when a
// camera shares too few joints with the others to be placed, when a new camera shares too few
// triangulated joints with those placed to set its distance (a scale that cannot be fixed), when
// no person has the joints the scale needs, and for everything refineRig refuses.
RigFromPeople rigFromPeople(const Rig& intrinsics, const std::vector<JointTrack>& tracks,
                            const RigFromPeopleOptions& options);

Json rigFromPeopleToJson(const RigFromPeople& r);
std::string rigFromPeopleText(const RigFromPeople& r);

}  // namespace mvreid
