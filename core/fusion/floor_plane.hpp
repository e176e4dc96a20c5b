#pragma once
// The floor the fused people stand on, from their ankles: a scene check that needs no ground
// truth (people are 1.4-2.1 m tall above it, their feet on it) and the ground of the 3D view.
//
// Feet stand on the floor while ankles the detector put on a knee or on another body scatter
// above it, so the floor is first the level (along `up`) where the ankles are densest, then the
// least-squares plane through the ankles near that level, so a tilted `up` is corrected. It is
// the plane of the ankles, a few centimetres above the floor itself (ankle height, and feet
// lifted while walking pull it up a little).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "skeleton/skeleton.hpp"

namespace mvreid {

struct FloorPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, pointing up
  double offset = 0.0;                                // height(X) = normal . X + offset
  int support = 0;                                    // ankles the plane was fitted to

  double height(const Eigen::Vector3d& X) const { return normal.dot(X) + offset; }
};

struct FloorOptions {
  // Half-width of the level band of the densest ankles, and of the band the plane is fitted to.
  double bandMetres = 0.1;
  // Ankles needed in the band; fewer gives no floor.
  int minSupport = 3;
  // The `up` given is the world's (the calibration's gravity): the plane stays level along it and
  // only its height is fitted. Ankles of a few people on a small patch (a treadmill) tilt a
  // freely fitted plane by tens of degrees.
  bool level = false;
};

// "x", "y", "z", "-x", "-y" or "-z" -> that unit axis (a calibration world's up: -y for CMU
// Panoptic, z for Qualisys). Anything else throws Error naming `field`.
Eigen::Vector3d worldAxisFromName(std::string_view name, const std::string& field = "up");
// The inverse: "x" ... "-z" for a unit axis, else the components, e.g. "(0.6, 0.8, 0)".
std::string worldAxisName(const Eigen::Vector3d& axis);

// The people's up direction: the mean of the unit vectors from the middle of the ankles to the
// neck over the skeletons with those joints. nullopt without any such skeleton.
std::optional<Eigen::Vector3d> estimateUpDirection(const std::vector<Skeleton3D>& people);

// The floor under the ankles of `people` (all frame-sets of a fixed rig may be pooled). `up` is
// the world's up direction when known (gravity), otherwise estimateUpDirection. nullopt when
// fewer than options.minSupport ankles lie in the densest band.
std::optional<FloorPlane> estimateFloorPlane(const std::vector<Skeleton3D>& people,
                                             std::optional<Eigen::Vector3d> up = std::nullopt,
                                             const FloorOptions& options = {});

// Height of the highest valid joint above the floor minus that of the lowest one; 0 without
// valid joints.
double statureAbove(const FloorPlane& floor, const Skeleton3D& skeleton);

// What a standing or walking adult looks like from the floor: a stature in range and the lower
// ankle on the floor (the ankle plane). A fused person outside it is usually an association of
// detections that belong to different people or to the background.
struct StanceLimits {
  double minStatureMetres = 1.2, maxStatureMetres = 2.2;
  double maxFootHeightMetres = 0.3;  // |height| of the lower ankle
};
bool standsPlausibly(const FloorPlane& floor, const Skeleton3D& skeleton, const StanceLimits& limits = {});

}  // namespace mvreid
