#pragma once
// Two calibrations of the same cameras compared: how far each camera moved (centre, cm; rotation,
// degrees; focal length, %), either as they are or after the similarity (rotation, translation,
// scale) that best lays one rig's cameras onto the other's: the gauge that reprojection alone
// cannot fix. Also the similarity itself applied to a rig, and a rig perturbed at random by given
// amounts, for tests and measurements.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/camera.hpp"

namespace mvreid {

// X' = scale * rotation * X + translation.
struct Similarity3 {
  double scale = 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& X) const { return scale * rotation * X + translation; }
};

// The rig re-expressed in the world X' = S(X): every camera's projections unchanged for the
// correspondingly moved points (R' = R Q^T, t' = s t - R' T for S = (s, Q, T)).
Rig transformRig(const Rig& rig, const Similarity3& S);

// The similarity that takes `from`'s cameras onto `to`'s (same ids, same order) in the least-squares
// sense over each camera's centre and the points one baseline along its three axes (so that the
// orientations count, and two cameras suffice): Umeyama's closed form. Throws Error when the rigs
// differ in cameras or their centres coincide (no scale to fit).
Similarity3 alignRigs(const Rig& from, const Rig& to);

struct CameraMove {
  std::string camera;
  double centreMetres = 0;  // |C' - C|
  double rotationDegrees = 0;  // angle of R' R^T
  double focalPercent = 0;     // 100 (fx' / fx - 1)
};

// Per camera (in `reference`'s order, matched by id) how `moved` differs from `reference`.
std::vector<CameraMove> cameraMoves(const Rig& reference, const Rig& moved);

struct RigPerturbation {
  double rotationDegrees = 0;     // each camera turned by exactly this much about a random axis
  double translationMetres = 0;   // each camera centre moved by exactly this much in a random direction
  double focalFraction = 0;       // fx and fy multiplied by 1 +- this (random sign)
  std::uint64_t seed = 1;
  bool keepFirstCamera = false;   // leave camera 0 as it is (its frame is the world)
};

// The rig with every camera (but the first, if asked) perturbed by the given amounts.
Rig perturbRig(const Rig& rig, const RigPerturbation& perturbation);

}  // namespace mvreid
