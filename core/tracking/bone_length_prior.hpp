#pragma once
// A bone-length prior in the fusion: a person's skeleton triangulated again from the very
// observations that made it, now minimising their reprojection error together with how far each
// bone is from the length it has over the person's track. Soft: an observation that disagrees
// keeps its say (the skeleton is not projected onto the lengths afterwards, which would move the
// joints off their rays). Per frame-set:
//   sum over observations  c rho(|reprojected - observed| / pixelScale)
//   + sum over bones       ((|X_a - X_b| - length) / toleranceMetres)^2
// with c the joint's confidence and rho Huber's loss (quadratic up to 3, then linear, so a wrong
// detection cannot drag the joint), solved by Levenberg-Marquardt from the triangulated joints.

#include <vector>

#include "fusion/fused_pose.hpp"
#include "geometry/camera.hpp"

namespace mvreid {

struct BonePrior {
  std::vector<double> lengths;     // per bone of skeletonBones(); NaN = no prior on that bone
  double toleranceMetres = 0.01;   // a bone this far off its length costs as much as ...
  double pixelScale = 5.0;         // ... an observation this many pixels off its detection
};

// The skeleton of `pose` fused again with the prior, from the observations that entered its
// triangulation (FusedPose::triangulates). Joints missing in pose.skeleton stay missing, joints
// without such observations stay where they are (and bones to them have no prior).
Skeleton3D fuseWithBonePrior(const Rig& rig, const FusedPose& pose, const BonePrior& prior);

}  // namespace mvreid
