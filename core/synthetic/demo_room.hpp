#pragma once
// The synthetic demo's room: a tiled floor and four painted walls with panels, skirting, a rail
// and posters, as flat coloured quads, and its picture from a camera (the empty room each frame
// of that camera starts from).

#include <array>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "geometry/camera.hpp"
#include "synthetic/demo_random.hpp"

namespace mvreid::synthetic {

// World: metres, z up, floor z = 0, the room centred on the origin, walls at x = +-kRoomX and
// y = +-kRoomY.
inline constexpr double kRoomX = 3.2, kRoomY = 3.0, kRoomHeight = 2.8;

struct Quad {
  std::array<Eigen::Vector3d, 4> corners;
  cv::Vec3d colour;  // BGR
};

// In drawing order (tiles before their grout fill, posters after their wall). Draws from `rng`.
std::vector<Quad> roomQuads(DemoRng& rng);

// The room seen by `camera`: a convex room seen from inside never occludes itself.
cv::Mat renderRoom(const Camera& camera, const std::vector<Quad>& quads);

}  // namespace mvreid::synthetic
