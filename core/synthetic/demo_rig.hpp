#pragma once
// The synthetic demo's cameras: calibrated pinhole cameras on the walls of the room, high up and
// looking down at the middle of the floor, each with its own focal length, principal point and
// (some) lens distortion.

#include "geometry/camera.hpp"

namespace mvreid::synthetic {

inline constexpr int kMaxDemoCameras = 32;

// Up to three cameras: the classic demo's (two corners and the middle of the opposite wall).
// More: spread evenly around the room, 0.3-0.4 m inside the walls at 2.3-2.7 m, all seeing the
// floor where the people walk. Focal lengths scale with `width` (the field of view stays).
Rig demoRig(int cameras, int width, int height);

}  // namespace mvreid::synthetic
