#include "fusion/person_association.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "geometry/projection.hpp"
#include "geometry/triangulation.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

struct Box {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  bool empty = true;
};

Box jointBox(const Skeleton2D& s) {
  Box b;
  for (int j = 0; j < kJointCount; ++j) {
    if (!s.valid[j]) continue;
    const auto& p = s.joints[j];
    if (b.empty) {
      b = {p.x(), p.y(), p.x(), p.y(), false};
    } else {
      b.x1 = std::min(b.x1, p.x());
      b.y1 = std::min(b.y1, p.y());
      b.x2 = std::max(b.x2, p.x());
      b.y2 = std::max(b.y2, p.y());
    }
  }
  return b;
}

double overlap(const Box& a, const Box& b) {
  if (a.empty || b.empty) return 0.0;
  const double iw = std::max(0.0, std::min(a.x2, b.x2) - std::max(a.x1, b.x1));
  const double ih = std::max(0.0, std::min(a.y2, b.y2) - std::max(a.y1, b.y1));
  const double inter = iw * ih;
  const double area = (a.x2 - a.x1) * (a.y2 - a.y1) + (b.x2 - b.x1) * (b.y2 - b.y1) - inter;
  return area > 0 ? inter / area : 0.0;
}

// Points that a left/right swap leaves in place: head, neck, shoulder centre, hip centre.
constexpr int kAnchors = 4;
using Anchors = std::array<std::optional<Eigen::Vector2d>, kAnchors>;

Anchors anchorsOf(const Skeleton2D& s) {
  Anchors a;
  auto joint = [&](Joint j) -> std::optional<Eigen::Vector2d> {
    const int i = static_cast<int>(j);
    if (!s.valid[i]) return std::nullopt;
    return s.joints[i];
  };
  auto mid = [&](Joint x, Joint y) -> std::optional<Eigen::Vector2d> {
    const auto p = joint(x), q = joint(y);
    if (!p || !q) return std::nullopt;
    return 0.5 * (*p + *q);
  };
  a[0] = joint(Joint::Head);
  a[1] = joint(Joint::Neck);
  a[2] = mid(Joint::RightShoulder, Joint::LeftShoulder);
  a[3] = mid(Joint::RightHip, Joint::LeftHip);
  return a;
}

double diagonal(const Camera& c) {
  const double d = std::hypot(c.width, c.height);
  return d > 0 ? d : 1000.0;
}

// Consistency of a group of views: error fraction, or +inf if implausible.
double groupError(const Rig& rig, const std::vector<std::pair<std::size_t, Anchors>>& group,
                  const AssociationOptions& o) {
  std::array<std::optional<Eigen::Vector3d>, kAnchors> X;
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i < kAnchors; ++i) {
    TriangulationNormal normal;
    int views = 0;
    for (const auto& [v, a] : group)
      if (a[i]) {
        normal.add(rig.cameras[v].extrinsics(), pixelToRay(rig.cameras[v], *a[i]));
        ++views;
      }
    if (views < 2) continue;
    X[i] = normal.solve();
    if (!X[i]) return std::numeric_limits<double>::infinity();
    for (const auto& [v, a] : group) {
      if (!a[i]) continue;
      if (!(depthInCamera(rig.cameras[v], *X[i]) > 0)) return std::numeric_limits<double>::infinity();
      sum += (projectPointUnchecked(rig.cameras[v], *X[i]) - *a[i]).norm() / diagonal(rig.cameras[v]);
      ++count;
    }
  }
  // The neck and the hip centre fix the torso; without them the group is not a person.
  if (!X[1] || !X[3] || count == 0) return std::numeric_limits<double>::infinity();
  const double torso = (*X[1] - *X[3]).norm();
  if (torso < o.minTorsoLength || torso > o.maxTorsoLength) return std::numeric_limits<double>::infinity();
  if (X[0] && (*X[0] - *X[1]).norm() > 0.6) return std::numeric_limits<double>::infinity();
  return sum / count;
}

}  // namespace

int PersonTrack::viewCount() const {
  int n = 0;
  for (int h : hypothesis) n += h >= 0;
  return n;
}

std::vector<PersonHypothesis> groupCandidates(const ViewCandidates& candidates, const GroupingOptions& options) {
  std::vector<int> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return candidates[a].score > candidates[b].score; });
  std::vector<Box> boxes(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) boxes[i] = jointBox(candidates[i].skeleton);
  std::vector<Anchors> anchors(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) anchors[i] = anchorsOf(candidates[i].skeleton);
  // Outlier joints stretch a box; the torso anchors say more about whose candidate it is.
  auto sameTorso = [&](int seed, int c) {
    const double height = boxes[seed].y2 - boxes[seed].y1;
    double sum = 0.0;
    int count = 0;
    for (int i = 0; i < kAnchors; ++i)
      if (anchors[seed][i] && anchors[c][i]) {
        sum += (*anchors[seed][i] - *anchors[c][i]).norm();
        ++count;
      }
    return count >= 2 && height > 0 && sum / count < options.maxAnchorDistance * height;
  };
  std::vector<bool> taken(candidates.size(), false);
  std::vector<PersonHypothesis> out;
  for (int seed : order) {
    if (taken[seed] || boxes[seed].empty) continue;
    PersonHypothesis h;
    for (int c : order)
      if (!taken[c] &&
          (c == seed || overlap(boxes[seed], boxes[c]) >= options.minOverlap || sameTorso(seed, c))) {
        taken[c] = true;
        h.members.push_back(c);
      }
    out.push_back(std::move(h));
  }
  return out;
}

std::vector<PersonTrack> associatePeople(const Rig& rig, const std::vector<ViewCandidates>& candidates,
                                         const std::vector<std::vector<PersonHypothesis>>& hypotheses,
                                         const AssociationOptions& o) {
  const std::size_t n = rig.cameras.size();
  if (candidates.size() != n || hypotheses.size() != n)
    throw Error("", "", "candidates", "expected one candidate list and one hypothesis list per camera");
  // Every hypothesis is a node; groups are sets of nodes with at most one per view.
  struct Node {
    std::size_t view;
    int hypothesis;
    Anchors anchors;
  };
  std::vector<Node> nodes;
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t h = 0; h < hypotheses[v].size(); ++h)
      nodes.push_back({v, static_cast<int>(h), anchorsOf(candidates[v][hypotheses[v][h].seed()].skeleton)});

  struct Edge {
    double error;
    int a, b;
  };
  std::vector<Edge> edges;
  for (std::size_t a = 0; a < nodes.size(); ++a)
    for (std::size_t b = a + 1; b < nodes.size(); ++b) {
      if (nodes[a].view == nodes[b].view) continue;
      const double e = groupError(rig, {{nodes[a].view, nodes[a].anchors}, {nodes[b].view, nodes[b].anchors}}, o);
      if (e <= o.maxErrorFraction) edges.push_back({e, static_cast<int>(a), static_cast<int>(b)});
    }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) { return x.error < y.error; });

  std::vector<int> groupOf(nodes.size());
  std::iota(groupOf.begin(), groupOf.end(), 0);
  std::vector<std::vector<int>> groups(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) groups[i] = {static_cast<int>(i)};
  std::vector<double> groupErr(nodes.size(), 0.0);
  for (const Edge& e : edges) {
    const int ga = groupOf[e.a], gb = groupOf[e.b];
    if (ga == gb) continue;
    bool clash = false;
    for (int x : groups[ga])
      for (int y : groups[gb]) clash = clash || nodes[x].view == nodes[y].view;
    if (clash) continue;
    std::vector<std::pair<std::size_t, Anchors>> merged;
    for (int x : groups[ga]) merged.push_back({nodes[x].view, nodes[x].anchors});
    for (int y : groups[gb]) merged.push_back({nodes[y].view, nodes[y].anchors});
    const double err = groupError(rig, merged, o);
    if (!(err <= o.maxErrorFraction)) continue;
    for (int y : groups[gb]) {
      groupOf[y] = ga;
      groups[ga].push_back(y);
    }
    groups[gb].clear();
    groupErr[ga] = err;
  }
  // Groups by size; a smaller group whose torso sits where a larger one's does is the same person
  // split by the per-view grouping, and is dropped.
  std::vector<std::size_t> bySize(groups.size());
  std::iota(bySize.begin(), bySize.end(), 0);
  std::stable_sort(bySize.begin(), bySize.end(),
                   [&](std::size_t a, std::size_t b) { return groups[a].size() > groups[b].size(); });
  std::vector<Eigen::Vector3d> necks;
  std::vector<PersonTrack> out;
  for (std::size_t g : bySize) {
    if (groups[g].size() < 2) continue;
    TriangulationNormal normal;
    int views = 0;
    for (int x : groups[g])
      if (nodes[x].anchors[1]) {
        normal.add(rig.cameras[nodes[x].view].extrinsics(), pixelToRay(rig.cameras[nodes[x].view], *nodes[x].anchors[1]));
        ++views;
      }
    const auto neck = views >= 2 ? normal.solve() : std::nullopt;
    if (!neck) continue;
    bool duplicate = false;
    for (const auto& other : necks) duplicate = duplicate || (other - *neck).norm() < o.minPersonDistance;
    if (duplicate) continue;
    necks.push_back(*neck);
    PersonTrack t;
    t.hypothesis.assign(n, -1);
    for (int x : groups[g]) t.hypothesis[nodes[x].view] = nodes[x].hypothesis;
    t.errorFraction = groupErr[g];
    out.push_back(std::move(t));
  }
  std::stable_sort(out.begin(), out.end(), [](const PersonTrack& a, const PersonTrack& b) {
    return a.viewCount() != b.viewCount() ? a.viewCount() > b.viewCount() : a.errorFraction < b.errorFraction;
  });
  return out;
}

std::vector<FusedPerson> fuseFrameSet(const Rig& rig, const std::vector<ViewCandidates>& candidates,
                                      const FrameSetFusionOptions& options) {
  const std::size_t n = rig.cameras.size();
  if (candidates.size() != n)
    throw Error("", "", "candidates",
                "expected candidates for " + std::to_string(n) + " cameras but got " + std::to_string(candidates.size()));
  std::vector<std::vector<PersonHypothesis>> hypotheses(n);
  for (std::size_t v = 0; v < n; ++v) hypotheses[v] = groupCandidates(candidates[v], options.grouping);
  std::vector<FusedPerson> people;
  for (const PersonTrack& track : associatePeople(rig, candidates, hypotheses, options.association)) {
    FusedPerson p;
    p.track = track;
    p.candidates.resize(n);
    p.members.resize(n);
    for (std::size_t v = 0; v < n; ++v) {
      if (track.hypothesis[v] < 0) continue;
      p.members[v] = hypotheses[v][track.hypothesis[v]].members;
      for (int c : p.members[v]) p.candidates[v].push_back(candidates[v][c]);
    }
    p.pose = fusePose(rig, p.candidates, options.fusion);
    // Report choices as indices of the full per-view lists.
    for (std::size_t v = 0; v < n; ++v)
      if (p.pose.chosen[v].index >= 0) p.pose.chosen[v].index = p.members[v][p.pose.chosen[v].index];
    people.push_back(std::move(p));
  }
  return people;
}

}  // namespace mvreid
