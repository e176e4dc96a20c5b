#include "geometry/triangulation.hpp"

#include <cmath>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "geometry/projection.hpp"

namespace mvreid {

double TriangulatedPoint::meanReprojectionErrorPx() const {
  if (reprojectionErrorPx.empty()) return 0.0;
  return std::accumulate(reprojectionErrorPx.begin(), reprojectionErrorPx.end(), 0.0) /
         static_cast<double>(reprojectionErrorPx.size());
}

void TriangulationNormal::add(const Matrix34d& pose, const Eigen::Vector3d& x, double weight) {
  const Matrix34d C = pose - x * (x.transpose() * pose);
  A.noalias() += weight * (C.transpose() * C);
}

std::optional<Eigen::Vector3d> TriangulationNormal::solve() const {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(A);
  if (eig.info() != Eigen::Success) return std::nullopt;
  const Eigen::Vector4d X = eig.eigenvectors().col(0);  // smallest eigenvalue first
  if (!(std::abs(X[3]) > 1e-12)) return std::nullopt;  // point at infinity
  const Eigen::Vector3d p = X.head<3>() / X[3];
  if (!p.allFinite()) return std::nullopt;
  return p;
}

std::optional<Eigen::Vector3d> triangulateRays(std::span<const Matrix34d> poses, std::span<const Eigen::Vector3d> rays,
                                              std::span<const double> weights) {
  TriangulationNormal normal;
  for (std::size_t i = 0; i < poses.size(); ++i) normal.add(poses[i], rays[i], weights.empty() ? 1.0 : weights[i]);
  return normal.solve();
}

TriangulatedPoint triangulate(const Rig& rig, std::span<const Observation> obs, const TriangulationOptions& options) {
  TriangulatedPoint result;
  if (obs.size() < 2) {
    result.failure = "needs at least two views, got " + std::to_string(obs.size());
    return result;
  }
  std::vector<Matrix34d> poses;
  std::vector<Eigen::Vector3d> rays;
  std::vector<double> weights;
  std::vector<Eigen::Vector3d> worldRays;
  for (const auto& o : obs) {
    if (o.camera >= rig.cameras.size()) {
      result.failure = "observation names camera index " + std::to_string(o.camera) + " outside the rig";
      return result;
    }
    if (!o.pixel.allFinite()) {
      result.failure = "observation in camera \"" + rig.cameras[o.camera].id + "\" is not finite";
      return result;
    }
    if (options.weighted && !(o.weight >= 0.0 && std::isfinite(o.weight))) {
      result.failure = "weight of camera \"" + rig.cameras[o.camera].id + "\" is negative or not finite";
      return result;
    }
    const Camera& cam = rig.cameras[o.camera];
    poses.push_back(cam.extrinsics());
    rays.push_back(pixelToRay(cam, o.pixel));
    weights.push_back(options.weighted ? o.weight : 1.0);
    worldRays.push_back(cam.R.transpose() * rays.back());
  }
  if (options.weighted) {
    int positive = 0;
    for (double w : weights) positive += w > 0.0;
    if (positive < 2) {
      result.failure = "needs at least two views with positive weight";
      return result;
    }
  }
  // Parallel rays from distinct centres meet at infinity; from one centre they carry no depth.
  double maxAngle = 0.0;
  for (std::size_t i = 0; i < worldRays.size(); ++i)
    for (std::size_t j = i + 1; j < worldRays.size(); ++j) {
      if (weights[i] <= 0 || weights[j] <= 0) continue;
      const double c = std::clamp(worldRays[i].dot(worldRays[j]), -1.0, 1.0);
      maxAngle = std::max(maxAngle, std::acos(c));
    }
  if (maxAngle * 180.0 / M_PI < options.minRayAngleDeg) {
    result.failure = "viewing rays are nearly parallel (largest angle " + std::to_string(maxAngle * 180.0 / M_PI) +
                     " deg, need " + std::to_string(options.minRayAngleDeg) + ")";
    return result;
  }
  auto X = triangulateRays(poses, rays, weights);
  if (!X) {
    result.failure = "no finite intersection of the viewing rays";
    return result;
  }
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const Camera& cam = rig.cameras[obs[i].camera];
    if (weights[i] > 0 && depthInCamera(cam, *X) < options.minDepth) {
      result.failure = "the intersection lies behind camera \"" + cam.id + "\"";
      return result;
    }
  }
  result.point = X;
  for (const auto& o : obs) {
    const Camera& cam = rig.cameras[o.camera];
    result.reprojectionErrorPx.push_back((projectPointUnchecked(cam, *X) - o.pixel).norm());
  }
  return result;
}

}  // namespace mvreid
