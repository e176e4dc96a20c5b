#pragma once
// A walking person's body at one instant: the 14 joints (the 3D ground truth) from the gait
// (hip and knee flexion, arms swinging against the legs, the lower foot on the floor) and the
// extra points the painter needs (head centre, hands, toes).

#include <Eigen/Core>

#include "skeleton/skeleton.hpp"
#include "synthetic/demo_people.hpp"
#include "synthetic/walking_paths.hpp"

namespace mvreid::synthetic {

struct Body {
  Skeleton3D skeleton;
  Eigen::Vector3d headCentre, forward, up, right;
  Eigen::Vector3d leftHandEnd, rightHandEnd, leftToe, rightToe;
  double headRadius;
};

Body walkingBody(const PersonSpec& person, const PathState& state);

}  // namespace mvreid::synthetic
