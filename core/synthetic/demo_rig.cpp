#include "synthetic/demo_rig.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "synthetic/demo_room.hpp"

namespace mvreid::synthetic {
namespace {

Camera lookAtCamera(const std::string& id, const Eigen::Vector3d& centre, const Eigen::Vector3d& target, double f,
                    double cxOffset, double cyOffset, int width, int height, std::vector<double> distortion) {
  const Eigen::Vector3d forward = (target - centre).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Camera c;
  c.id = id;
  c.width = width;
  c.height = height;
  c.R.row(0) = right.transpose();
  c.R.row(1) = down.transpose();
  c.R.row(2) = forward.transpose();
  c.t = -c.R * centre;
  c.K << f, 0, (width - 1) / 2.0 + cxOffset, 0, f, (height - 1) / 2.0 + cyOffset, 0, 0, 1;
  c.distortion = std::move(distortion);
  return c;
}

// Fractional part of i * step: a well spread sequence in [0, 1) without a random stream, so the
// cameras do not change with the seed.
double spread(int i, double step) {
  const double v = i * step;
  return v - std::floor(v);
}

}  // namespace

Rig demoRig(int cameras, int width, int height) {
  const double s = width / 640.0;  // keep the field of view if the size changes
  Rig rig;
  rig.world = WorldFrame::Source;
  rig.source = {"synthetic", "world-to-camera R,t; room frame, z up, floor z = 0", "metres", ""};
  const std::vector<double> barrel = {-0.03, 0.004, 0.0, 0.0, 0.0};
  if (cameras <= 3) {
    const Camera classic[] = {
        lookAtCamera("cam1", {-2.9, -2.6, 2.5}, {0.0, 0.0, 0.9}, 480 * s, 3.0, -2.0, width, height, {}),
        lookAtCamera("cam2", {2.9, -2.6, 2.4}, {0.0, 0.0, 0.85}, 470 * s, -4.0, 1.5, width, height, {}),
        lookAtCamera("cam3", {0.3, 2.8, 2.6}, {0.0, -0.2, 0.9}, 450 * s, 1.0, 3.0, width, height, barrel)};
    rig.cameras.assign(classic, classic + std::max(cameras, 0));
    return rig;
  }
  const double insetX = kRoomX - 0.3, insetY = kRoomY - 0.4;
  for (int i = 0; i < cameras; ++i) {
    // cam1 in the corner of the classic cam1, the others anticlockwise on a rectangle inside the walls.
    const double angle = -0.75 * std::numbers::pi + 2 * std::numbers::pi * i / cameras;
    const double c = std::cos(angle), sn = std::sin(angle);
    const double r = std::min(insetX / std::max(std::abs(c), 1e-9), insetY / std::max(std::abs(sn), 1e-9));
    const Eigen::Vector3d centre(r * c, r * sn, 2.3 + 0.4 * spread(i, 0.618034));
    // Aimed lower and wider than the classic cameras: people pass closer to a wall.
    const Eigen::Vector3d target(0.15 * std::sin(1.7 * i), 0.15 * std::cos(2.3 * i), 0.55 + 0.1 * spread(i, 0.414214));
    const double f = (410 + 40 * spread(i, 0.381966)) * s;
    rig.cameras.push_back(lookAtCamera("cam" + std::to_string(i + 1), centre, target, f, 4.0 * std::sin(2.9 * i),
                                       3.0 * std::cos(1.9 * i), width, height,
                                       i % 3 == 2 ? barrel : std::vector<double>{}));
  }
  return rig;
}

}  // namespace mvreid::synthetic
