#pragma once
// Synthetic rigs and people for the fusion tests and benchmark: cameras on a circle looking at
// the middle of the room, a standing 14-joint skeleton, exact projections and noisy candidates.

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "geometry/camera.hpp"
#include "geometry/projection.hpp"
#include "pose/pose_candidate.hpp"
#include "skeleton/skeleton.hpp"
#include "support/look_at_camera.hpp"

namespace mvreid::test {

inline Camera lookAtCamera(const std::string& id, const Eigen::Vector3d& centre, const Eigen::Vector3d& target,
                           double focal = 500.0, int width = 640, int height = 480) {
  Eigen::Matrix3d K;
  K << focal, 0, width / 2.0 - 0.5, 0, focal, height / 2.0 - 0.5, 0, 0, 1;
  return lookAtCamera(id, centre, target, K, width, height);
}

// n cameras evenly on a circle of `radius` metres at 2 m height, phase-shifted by `phase`.
inline Rig circleRig(int n, double radius = 4.0, double phase = 0.3) {
  Rig rig;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2.0 * M_PI * i / n;
    rig.cameras.push_back(lookAtCamera("cam" + std::to_string(i + 1),
                                       Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), 2.0 + 0.1 * i),
                                       Eigen::Vector3d(0, 0, 1.0)));
  }
  return rig;
}

// A person standing at `base` (feet on z = 0), facing +x, about 1.75 m tall, arms slightly out.
inline Skeleton3D standingPerson(const Eigen::Vector3d& base = Eigen::Vector3d::Zero(), double scale = 1.0) {
  // (forward, left, up) of each joint in project order; "left" is the person's left.
  const double p[kJointCount][3] = {
      {0.02, 0.0, 1.70},  {0.0, 0.0, 1.50},   {0.0, -0.20, 1.45}, {0.05, -0.28, 1.18}, {0.15, -0.30, 0.95},
      {0.0, 0.20, 1.45},  {-0.04, 0.27, 1.17}, {0.02, 0.33, 0.93}, {0.0, -0.12, 0.95}, {0.08, -0.13, 0.52},
      {0.0, -0.14, 0.08}, {0.0, 0.12, 0.95},  {-0.05, 0.13, 0.51}, {0.02, 0.15, 0.08}};
  Skeleton3D s;
  for (int j = 0; j < kJointCount; ++j) {
    // Facing +x with z up: left = +y.
    s.joints[j] = base + scale * Eigen::Vector3d(p[j][0], p[j][1], p[j][2]);
    s.valid[j] = true;
  }
  return s;
}

inline Skeleton2D projectSkeleton(const Camera& cam, const Skeleton3D& s) {
  Skeleton2D out;
  for (int j = 0; j < kJointCount; ++j) {
    out.joints[j] = projectPointUnchecked(cam, s.joints[j]);
    out.valid[j] = s.valid[j];
  }
  return out;
}

inline Skeleton2D jitter(const Skeleton2D& s, double sigma, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, sigma);
  Skeleton2D out = s;
  for (int j = 0; j < kJointCount; ++j) out.joints[j] += Eigen::Vector2d(noise(rng), noise(rng));
  return out;
}

// k candidates around the exact projection: Gaussian noise, a chance of a left/right swap and of
// per-joint outliers; scores fall with rank.
inline ViewCandidates noisyCandidates(const Skeleton2D& truth, int k, double sigma, double swapP, double outlierP,
                                      std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ViewCandidates out;
  for (int i = 0; i < k; ++i) {
    PoseCandidate c;
    c.skeleton = jitter(u(rng) < swapP ? truth.mirrored() : truth, sigma, rng);
    for (int j = 0; j < kJointCount; ++j)
      if (u(rng) < outlierP) {
        const double a = 2 * M_PI * u(rng), r = 60.0 * std::sqrt(u(rng));
        c.skeleton.joints[j] += Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
      }
    c.score = -0.1 * i - 0.05 * u(rng);
    out.push_back(c);
  }
  return out;
}

}  // namespace mvreid::test
