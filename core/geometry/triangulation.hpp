#pragma once
// n-view triangulation (§2.3): for each view the unit ray x of the observation must be
// parallel to [R|t] X, i.e. (I - x x^T) [R|t] X = 0; the stacked rows are solved through
// the null space of the 4x4 normal matrix. Degenerate input is rejected with a reason.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/camera.hpp"

namespace mvreid {

struct Observation {
  std::size_t camera = 0;  // index into the rig
  Eigen::Vector2d pixel;   // distorted pixel as seen in the image
  double weight = 1.0;     // confidence; only the weighted variant uses it
};

struct TriangulationOptions {
  bool weighted = false;
  // Rays closer to parallel than this (degrees, largest pairwise angle) are degenerate.
  double minRayAngleDeg = 0.5;
  // A point with depth below this (metres) in any observing camera is rejected.
  double minDepth = 1e-6;
};

struct TriangulatedPoint {
  std::optional<Eigen::Vector3d> point;
  std::string failure;                      // why point is empty
  std::vector<double> reprojectionErrorPx;  // per observation, in input order (empty on failure)

  explicit operator bool() const { return point.has_value(); }
  double meanReprojectionErrorPx() const;
};

TriangulatedPoint triangulate(const Rig& rig, std::span<const Observation> observations,
                              const TriangulationOptions& options = {});

// The algebraic core on calibrated data: `poses` are [R|t] and `rays` unit viewing rays in the
// camera frames. Returns the point or nullopt if the normal matrix has no clear null space.
// No degeneracy checks beyond that: for hot loops that checked their input already.
std::optional<Eigen::Vector3d> triangulateRays(std::span<const Matrix34d> poses, std::span<const Eigen::Vector3d> rays,
                                              std::span<const double> weights = {});

// Accumulates the 4x4 normal matrix one view at a time, so searches over candidate
// tuples can reuse partial sums.
struct TriangulationNormal {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  void add(const Matrix34d& pose, const Eigen::Vector3d& unitRay, double weight = 1.0);
  std::optional<Eigen::Vector3d> solve() const;
};

}  // namespace mvreid
