#pragma once
// Which annotated person a fused skeleton is, however it faces. A skeleton whose left and right
// are exchanged as a whole (it faces backwards) reprojects exactly as well as the right one, yet
// joint for joint it lies a shoulder's or a hip's width from its own person, often farther than
// from nobody: matching by the plain joint distance loses it. Here every left/right pair of joints
// (shoulders, elbows, wrists, hips, knees, ankles) is compared in the nearer of its two pairings,
// head and neck as they are, so a distance does not depend on which side the skeleton calls left.
// The same measure says whether the skeleton as a whole is closer mirrored than as it is: a
// mirrored person, to be counted as such, with its error as fused and as if unmirrored.
//
// The measure of the one rule that ties fused people to annotated ones
// (fusion/fused_person_identity.hpp: pose evaluation, re-identification's labels, the studio's
// pose error), in 2D (pixels of one view, or summed over views), and of pose evaluation's 3D
// joint error (metres, against annotations triangulated from their views).

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "skeleton/skeleton.hpp"

namespace mvreid {

// Distances of an estimated skeleton to a true one, accumulated over the joints both have (and,
// with add(), over several views). Sums and counts, so views combine before the means are taken.
struct SkeletonDistance {
  double asIsSum = 0.0;  // joint to the same joint
  int asIsJoints = 0;
  double mirroredSum = 0.0;  // joint to the mirrored joint (head and neck to themselves)
  int mirroredJoints = 0;
  double sideFreeSum = 0.0;  // each left/right pair in its nearer pairing, head and neck as they are
  int sideFreeJoints = 0;

  void add(const SkeletonDistance& other);
  // Means per joint; infinity when no joint was compared.
  double asIs() const;
  double mirrored() const;
  double sideFree() const;
  // The skeleton as a whole lies nearer its truth with left and right exchanged.
  bool mirroredIsCloser() const { return mirroredJoints > 0 && mirrored() < asIs(); }
};

SkeletonDistance compareSkeletons(const Skeleton2D& estimate, const Skeleton2D& truth);
SkeletonDistance compareSkeletons(const Skeleton3D& estimate, const Skeleton3D& truth);
// Against joints located where annotated (nullopt: not located).
SkeletonDistance compareSkeletons(const Skeleton3D& estimate, const PerJoint<std::optional<Eigen::Vector3d>>& truth);

}  // namespace mvreid
