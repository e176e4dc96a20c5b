#include "fusion/pose_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "geometry/projection.hpp"
#include "geometry/triangulation.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

void checkViews(const Rig& rig, const std::vector<ViewCandidates>& candidates) {
  if (candidates.size() != rig.cameras.size())
    throw Error("", "", "candidates",
                "expected candidates for " + std::to_string(rig.cameras.size()) + " cameras but got " +
                    std::to_string(candidates.size()));
}

// Skeletons entering the MRE search for one view and what each of them is.
struct Expanded {
  std::vector<Skeleton2D> skeletons;
  std::vector<CandidateChoice> origin;
};

Expanded expand(const ViewCandidates& all, const std::vector<int>& indices, bool flipAware) {
  Expanded e;
  for (int i : indices) {
    e.skeletons.push_back(all[i].skeleton);
    e.origin.push_back({i, false, false});
    if (flipAware) {
      e.skeletons.push_back(all[i].skeleton.mirrored());
      e.origin.push_back({i, true, false});
    }
  }
  return e;
}

// Indices of the first k candidates by score.
std::vector<int> topIndices(const ViewCandidates& candidates, int k) {
  std::vector<int> idx(candidates.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(),
                   [&](int a, int b) { return candidates[a].score > candidates[b].score; });
  if (k > 0 && static_cast<int>(idx.size()) > k) idx.resize(k);
  return idx;
}

FusedPose searchAndTriangulate(const Rig& rig, const std::vector<Expanded>& views, MreSearchMode mode,
                               FusionMethod method, int threads = 1, const std::atomic<bool>* cancel = nullptr) {
  std::vector<std::vector<Skeleton2D>> perView(views.size());
  for (std::size_t v = 0; v < views.size(); ++v) perView[v] = views[v].skeletons;
  const MreSearchResult r = searchMinimumReprojectionError(rig, perView, mode, threads, cancel);
  std::vector<Skeleton2D> observed(views.size());
  std::vector<CandidateChoice> chosen(views.size());
  int used = 0, mirrored = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    if (r.choice[v] < 0) continue;
    observed[v] = views[v].skeletons[r.choice[v]];
    chosen[v] = views[v].origin[r.choice[v]];
    ++used;
    mirrored += chosen[v].mirrored;
  }
  // Mirroring every view gives the same 3D points with left and right exchanged and the same
  // error; keep the labelling of the majority of the detections.
  if (2 * mirrored > used)
    for (std::size_t v = 0; v < views.size(); ++v) {
      if (r.choice[v] < 0) continue;
      observed[v] = observed[v].mirrored();
      chosen[v].mirrored = !chosen[v].mirrored;
    }
  FusedPose out = triangulateSkeletons(rig, observed);
  out.method = method;
  out.chosen = chosen;
  out.tuplesEvaluated = r.evaluated;
  out.tuplesTotal = r.total;
  out.search = r.strategy;
  out.searchCertified = r.certified;
  out.searchGapPx = r.gapPx();
  return out;
}

double meanViewError(const FusedPose& pose, std::size_t v) {
  double sum = 0.0;
  int count = 0;
  for (double e : pose.errorPx[v])
    if (std::isfinite(e)) {
      sum += e;
      ++count;
    }
  return count ? sum / count : 0.0;
}

}  // namespace

Json fusionOptionsToJson(const FusionOptions& o) {
  Json j = {{"method", fusionMethodName(o.method)},
            {"k", o.k},
            {"flip_aware", o.flipAware},
            {"robust", o.robust},
            {"search", mreSearchModeName(o.search)}};
  if (o.robustJoints) j["robust_joints"] = true;
  if (o.robust || o.robustJoints) {
    j["robust_ratio"] = o.robustRatio;
    j["robust_min_error_px"] = o.robustMinErrorPx;
  }
  return j;
}

int bestCandidateIndex(const ViewCandidates& candidates) {
  int best = -1;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (best < 0 || candidates[i].score > candidates[best].score) best = static_cast<int>(i);
  return best;
}

ViewCandidates topCandidates(const ViewCandidates& candidates, int k) {
  ViewCandidates out;
  for (int i : topIndices(candidates, k)) out.push_back(candidates[i]);
  return out;
}

Skeleton2D clusterCentroid(const ViewCandidates& candidates) {
  Skeleton2D out;
  for (int j = 0; j < kJointCount; ++j) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int count = 0;
    for (const auto& c : candidates)
      if (c.skeleton.valid[j]) {
        sum += c.skeleton.joints[j];
        ++count;
      }
    if (count) {
      out.joints[j] = sum / count;
      out.valid[j] = true;
    }
  }
  return out;
}

FusedPose fuseBestDetections(const Rig& rig, const std::vector<ViewCandidates>& candidates, bool flipAware) {
  checkViews(rig, candidates);
  std::vector<Expanded> views(candidates.size());
  for (std::size_t v = 0; v < candidates.size(); ++v) {
    const int b = bestCandidateIndex(candidates[v]);
    if (b >= 0) views[v] = expand(candidates[v], {b}, flipAware);
  }
  // Without flips there is one tuple; with flips the search picks each view's orientation.
  return searchAndTriangulate(rig, views, MreSearchMode::Pruned, FusionMethod::BestDetections);
}

FusedPose fuseClusterCentroids(const Rig& rig, const std::vector<ViewCandidates>& candidates, int k) {
  checkViews(rig, candidates);
  std::vector<Skeleton2D> observed(candidates.size());
  std::vector<CandidateChoice> chosen(candidates.size());
  for (std::size_t v = 0; v < candidates.size(); ++v) {
    if (candidates[v].empty()) continue;
    observed[v] = clusterCentroid(topCandidates(candidates[v], k));
    chosen[v].centroid = true;
  }
  FusedPose out = triangulateSkeletons(rig, observed);
  out.method = FusionMethod::ClusterCentroids;
  out.chosen = chosen;
  return out;
}

FusedPose fuseMinimumReprojectionError(const Rig& rig, const std::vector<ViewCandidates>& candidates, int k,
                                       bool flipAware, MreSearchMode search, int searchThreads,
                                       const std::atomic<bool>* cancel) {
  checkViews(rig, candidates);
  std::vector<Expanded> views(candidates.size());
  for (std::size_t v = 0; v < candidates.size(); ++v)
    views[v] = expand(candidates[v], topIndices(candidates[v], k), flipAware);
  return searchAndTriangulate(rig, views, search, FusionMethod::MinimumReprojectionError, searchThreads, cancel);
}

namespace {

// Per joint: the observation the other views disagree with most, left out when it dominates.
FusedPose dropDominatingJointViews(const Rig& rig, const FusedPose& pose, const FusionOptions& o) {
  const std::size_t n = pose.viewCount();
  std::vector<PerJoint<bool>> excluded(n, PerJoint<bool>{});
  bool any = false;
  for (int j = 0; j < kJointCount; ++j) {
    std::vector<std::size_t> views;
    for (std::size_t v = 0; v < n; ++v)
      if (pose.viewUsed[v] && pose.observed[v].valid[j]) views.push_back(v);
    if (views.size() < 3) continue;
    std::size_t worst = n;
    double worstRatio = 0.0, worstError = 0.0;
    std::vector<double> others;
    for (std::size_t drop : views) {
      // The others must triangulate properly on their own (rays not near parallel, the point in
      // front of every camera, the left-out one included), or two views would fling it away.
      std::vector<Observation> obs;
      for (std::size_t v : views)
        if (v != drop) obs.push_back({v, pose.observed[v].joints[j]});
      const TriangulatedPoint t = triangulate(rig, obs, {.minRayAngleDeg = 2.0});
      if (!t) continue;
      const std::optional<Eigen::Vector3d> X = t.point;
      if (!(depthInCamera(rig.cameras[drop], *X) > 0)) continue;
      const double self = (projectPointUnchecked(rig.cameras[drop], *X) - pose.observed[drop].joints[j]).norm();
      others.clear();
      for (std::size_t v : views)
        if (v != drop) others.push_back((projectPointUnchecked(rig.cameras[v], *X) - pose.observed[v].joints[j]).norm());
      std::nth_element(others.begin(), others.begin() + others.size() / 2, others.end());
      const double ratio = self / std::max(others[others.size() / 2], 1e-3);
      if (std::isfinite(self) && ratio > worstRatio) {
        worstRatio = ratio;
        worstError = self;
        worst = drop;
      }
    }
    if (worst < n && worstRatio > o.robustRatio && worstError > o.robustMinErrorPx) {
      excluded[worst][j] = true;
      any = true;
    }
  }
  if (!any) return pose;
  FusedPose out = triangulateSkeletons(rig, pose.observed, pose.viewUsed, excluded);
  out.method = pose.method;
  out.chosen = pose.chosen;
  out.tuplesEvaluated = pose.tuplesEvaluated;
  out.tuplesTotal = pose.tuplesTotal;
  out.search = pose.search;
  out.searchCertified = pose.searchCertified;
  out.searchGapPx = pose.searchGapPx;
  return out;
}

FusedPose fusePoseViews(const Rig& rig, const std::vector<ViewCandidates>& candidates, const FusionOptions& o) {
  auto run = [&](const std::vector<ViewCandidates>& c) {
    switch (o.method) {
      case FusionMethod::BestDetections: return fuseBestDetections(rig, c, o.flipAware);
      case FusionMethod::ClusterCentroids: return fuseClusterCentroids(rig, c, o.k);
      case FusionMethod::MinimumReprojectionError:
        return fuseMinimumReprojectionError(rig, c, o.k, o.flipAware, o.search, o.searchThreads, o.cancel);
    }
    return fuseMinimumReprojectionError(rig, c, o.k, o.flipAware, o.search, o.searchThreads, o.cancel);
  };
  FusedPose pose = run(candidates);
  if (!o.robust || pose.usedViewCount() < 3) return pose;

  // Leave one view out at a time: a dominating view is one the others disagree with, i.e. its
  // error against the triangulation of the others is large while theirs stays small.
  std::size_t worst = pose.viewCount();
  double worstRatio = 0.0, worstError = 0.0;
  for (std::size_t v = 0; v < pose.viewCount(); ++v) {
    if (!pose.viewUsed[v]) continue;
    std::vector<bool> use = pose.viewUsed;
    use[v] = false;
    const FusedPose without = triangulateSkeletons(rig, pose.observed, use);
    const double self = meanViewError(without, v);
    std::vector<double> others;
    for (std::size_t w = 0; w < pose.viewCount(); ++w)
      if (use[w]) others.push_back(meanViewError(without, w));
    std::nth_element(others.begin(), others.begin() + others.size() / 2, others.end());
    const double ratio = self / std::max(others[others.size() / 2], 1e-3);
    if (ratio > worstRatio) {
      worstRatio = ratio;
      worstError = self;
      worst = v;
    }
  }
  if (worst == pose.viewCount() || !(worstRatio > o.robustRatio && worstError > o.robustMinErrorPx)) return pose;

  // Fuse again without the dominating view; it is still measured against what it proposed.
  std::vector<ViewCandidates> reduced = candidates;
  reduced[worst].clear();
  FusedPose again = run(reduced);
  std::vector<Skeleton2D> observed = again.observed;
  observed[worst] = pose.observed[worst];
  std::vector<bool> use = again.viewUsed;
  use[worst] = false;
  FusedPose out = triangulateSkeletons(rig, observed, use);
  out.method = again.method;
  out.chosen = again.chosen;
  out.chosen[worst] = pose.chosen[worst];
  out.tuplesEvaluated = pose.tuplesEvaluated + again.tuplesEvaluated;
  out.tuplesTotal = again.tuplesTotal;
  // The view left out was chosen from the first search's tuple: both must be proven.
  out.search = again.search;
  out.searchCertified = pose.searchCertified && again.searchCertified;
  out.searchGapPx = std::max(pose.searchGapPx, again.searchGapPx);
  return out;
}

}  // namespace

FusedPose fusePose(const Rig& rig, const std::vector<ViewCandidates>& candidates, const FusionOptions& o) {
  checkViews(rig, candidates);
  FusedPose pose = fusePoseViews(rig, candidates, o);
  return o.robustJoints ? dropDominatingJointViews(rig, pose, o) : pose;
}

}  // namespace mvreid
