#pragma once
// Which way a skeleton faces and whether evidence says it is mirrored. A skeleton's facing is the
// horizontal direction its chest points: up x its right side. Its mirror image (left and right
// exchanged as a whole) faces exactly the other way and reprojects exactly as well, so only
// evidence of the front can choose between the two: each piece of evidence (fusion/person_facing.hpp)
// is a direction with a weight, the log-odds of its being the front, and counts for the skeleton
// as it is by weight x cos(angle between the two), against it when negative.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "fusion/person_facing.hpp"
#include "skeleton/skeleton.hpp"

namespace mvreid {

// The horizontal direction (unit, perpendicular to `up`) a skeleton faces: up x its right
// side (right hip - left hip plus right shoulder - left shoulder). nullopt without a hip or a
// shoulder pair, or when the side lies along `up`.
std::optional<Eigen::Vector3d> facingDirection(const Skeleton3D& skeleton, const Eigen::Vector3d& up);

// `v` without its component along `up`, made unit; nullopt when it (nearly) lies along `up`.
std::optional<Eigen::Vector3d> horizontalDirection(const Eigen::Vector3d& v, const Eigen::Vector3d& up);

// Up for one person: the neck above the hip centre (unit); nullopt without them.
std::optional<Eigen::Vector3d> bodyUpDirection(const Skeleton3D& skeleton);

// The log-odds, given `evidence`, that a skeleton facing `facing` has the person's left and
// right: per piece of evidence its weight times how clearly it points to the front or the back
// of the skeleton: cos(angle), counted from kFacingAmbiguity (a direction within about 17
// degrees of the skeleton's side says nothing: the head turns on the chest, and a fused chest is
// itself some degrees off). Positive for it, negative for its mirror image.
inline constexpr double kFacingAmbiguity = 0.3;
double facingSupport(const Eigen::Vector3d& facing, const std::vector<FacingEvidence>& evidence);

// The facing of a skeleton given the evidence: swapped when the support is negative (the
// caller exchanges the skeleton's sides), the direction of the skeleton once swapped, and the
// confidence 1 / (1 + exp(-|support|)). nullopt when the skeleton has no facing.
std::optional<PersonFacing> decideFacing(const Skeleton3D& skeleton, const Eigen::Vector3d& up,
                                         std::vector<FacingEvidence> evidence);

}  // namespace mvreid
