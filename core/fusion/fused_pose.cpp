#include "fusion/fused_pose.hpp"

#include <cmath>
#include <limits>

#include "geometry/projection.hpp"
#include "geometry/triangulation.hpp"
#include "util/error.hpp"

namespace mvreid {

std::string_view fusionMethodName(FusionMethod method) {
  switch (method) {
    case FusionMethod::BestDetections: return "best";
    case FusionMethod::ClusterCentroids: return "centroid";
    case FusionMethod::MinimumReprojectionError: return "mre";
  }
  return "mre";
}

FusionMethod fusionMethodFromName(std::string_view name, const std::string& field) {
  if (name == "best") return FusionMethod::BestDetections;
  if (name == "centroid") return FusionMethod::ClusterCentroids;
  if (name == "mre") return FusionMethod::MinimumReprojectionError;
  throw Error("", "", field, "expected best, centroid or mre but got \"" + std::string(name) + "\"");
}

int FusedPose::usedViewCount() const {
  int n = 0;
  for (bool u : viewUsed) n += u;
  return n;
}

double FusedPose::meanErrorPx() const {
  double sum = 0.0;
  int count = 0;
  for (std::size_t v = 0; v < errorPx.size(); ++v) {
    if (v < viewUsed.size() && !viewUsed[v]) continue;
    for (double e : errorPx[v])
      if (std::isfinite(e)) {
        sum += e;
        ++count;
      }
  }
  return count ? sum / count : 0.0;
}

bool FusedPose::triangulates(std::size_t view, int joint) const {
  return view < viewUsed.size() && viewUsed[view] && observed[view].valid[joint] &&
         (excluded.empty() || !excluded[view][joint]);
}

FusedPose triangulateSkeletons(const Rig& rig, const std::vector<Skeleton2D>& observed, const std::vector<bool>& use) {
  return triangulateSkeletons(rig, observed, use, {});
}

FusedPose triangulateSkeletons(const Rig& rig, const std::vector<Skeleton2D>& observed, const std::vector<bool>& use,
                               const std::vector<PerJoint<bool>>& excluded) {
  const std::size_t n = rig.cameras.size();
  if (observed.size() != n)
    throw Error("", "", "observations",
                "expected one skeleton per camera (" + std::to_string(n) + ") but got " + std::to_string(observed.size()));
  if (!use.empty() && use.size() != n) throw Error("", "", "views", "expected one flag per camera");
  if (!excluded.empty() && excluded.size() != n) throw Error("", "", "views", "expected one exclusion mask per camera");
  FusedPose out;
  out.observed = observed;
  out.chosen.assign(n, CandidateChoice{});
  out.viewUsed.assign(n, false);
  for (std::size_t v = 0; v < n; ++v) {
    const bool any = [&] {
      for (bool b : observed[v].valid)
        if (b) return true;
      return false;
    }();
    out.viewUsed[v] = any && (use.empty() || use[v]);
  }
  out.excluded = excluded;
  std::vector<Matrix34d> poses(n);
  for (std::size_t v = 0; v < n; ++v) poses[v] = rig.cameras[v].extrinsics();

  for (int j = 0; j < kJointCount; ++j) {
    TriangulationNormal normal;
    int views = 0;
    for (std::size_t v = 0; v < n; ++v) {
      if (!out.triangulates(v, j)) continue;
      normal.add(poses[v], pixelToRay(rig.cameras[v], observed[v].joints[j]), observed[v].confidence[j]);
      ++views;
    }
    if (views < 2) continue;
    const auto X = normal.solve();
    if (!X) continue;
    out.skeleton.joints[j] = *X;
    out.skeleton.valid[j] = true;
  }
  reprojectPose(rig, out);
  return out;
}

void reprojectPose(const Rig& rig, FusedPose& pose) {
  const std::size_t n = rig.cameras.size();
  pose.reprojected.assign(n, Skeleton2D{});
  PerJoint<double> unmeasured;
  unmeasured.fill(std::numeric_limits<double>::quiet_NaN());
  pose.errorPx.assign(n, unmeasured);
  pose.viewErrorPx.assign(n, 0.0);
  pose.jointErrorPx.fill(0.0);
  pose.totalErrorPx = 0.0;
  for (int j = 0; j < kJointCount; ++j) {
    if (!pose.skeleton.valid[j]) continue;
    const Eigen::Vector3d& X = pose.skeleton.joints[j];
    for (std::size_t v = 0; v < n; ++v) {
      const Eigen::Vector2d p = projectPointUnchecked(rig.cameras[v], X);
      if (!p.allFinite()) continue;
      pose.reprojected[v].joints[j] = p;
      pose.reprojected[v].valid[j] = depthInCamera(rig.cameras[v], X) > 0.0;
      if (v >= pose.observed.size() || !pose.observed[v].valid[j]) continue;
      const double e = (p - pose.observed[v].joints[j]).norm();
      pose.errorPx[v][j] = e;
      pose.viewErrorPx[v] += e;
      if (v < pose.viewUsed.size() && pose.viewUsed[v]) {
        pose.jointErrorPx[j] += e;
        pose.totalErrorPx += e;
      }
    }
  }
}

FusedPose mirroredFusedPose(const FusedPose& pose) {
  FusedPose out = pose;
  auto swap = [](auto& perJoint, const auto& from) {
    for (int j = 0; j < kJointCount; ++j) perJoint[j] = from[mirroredJoint(j)];
  };
  swap(out.skeleton.joints, pose.skeleton.joints);
  swap(out.skeleton.valid, pose.skeleton.valid);
  swap(out.jointErrorPx, pose.jointErrorPx);
  for (std::size_t v = 0; v < pose.observed.size(); ++v) out.observed[v] = pose.observed[v].mirrored();
  for (std::size_t v = 0; v < pose.reprojected.size(); ++v) out.reprojected[v] = pose.reprojected[v].mirrored();
  for (std::size_t v = 0; v < pose.errorPx.size(); ++v) swap(out.errorPx[v], pose.errorPx[v]);
  for (std::size_t v = 0; v < pose.excluded.size(); ++v) swap(out.excluded[v], pose.excluded[v]);
  for (auto& c : out.chosen)
    if (c.index >= 0) c.mirrored = !c.mirrored;
  return out;
}

}  // namespace mvreid
