#include "fusion/person_association.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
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

// A hypothesis as the association sees it.
struct Node {
  std::size_t view;
  int hypothesis;
  Anchors anchors;
  double heightPx;  // joint box height of the seed
};

struct GroupFit {
  bool ok = false;
  double errorFraction = std::numeric_limits<double>::infinity();  // mean over views, / diagonal
  std::array<std::optional<Eigen::Vector3d>, kAnchors> X;
};

// Triangulates the anchors of a group (at most one node per view) and checks it: every view's
// mean anchor error within both tolerances, points in front of the cameras, a plausible torso.
GroupFit fitGroup(const Rig& rig, const std::vector<Node>& nodes, const std::vector<int>& group,
                  const AssociationOptions& o) {
  GroupFit fit;
  for (int i = 0; i < kAnchors; ++i) {
    TriangulationNormal normal;
    int views = 0;
    for (int g : group) {
      const Node& n = nodes[g];
      if (!n.anchors[i]) continue;
      normal.add(rig.cameras[n.view].extrinsics(), pixelToRay(rig.cameras[n.view], *n.anchors[i]));
      ++views;
    }
    if (views >= 2) fit.X[i] = normal.solve();
  }
  // The neck and the hip centre fix the torso; without them the group is not a person.
  if (!fit.X[1] || !fit.X[3]) return fit;
  const double torso = (*fit.X[1] - *fit.X[3]).norm();
  if (torso < o.minTorsoLength || torso > o.maxTorsoLength) return fit;
  if (fit.X[0] && (*fit.X[0] - *fit.X[1]).norm() > 0.6) return fit;
  double sum = 0.0;
  for (int g : group) {
    const Node& n = nodes[g];
    const Camera& cam = rig.cameras[n.view];
    double px = 0.0;
    int count = 0;
    for (int i = 0; i < kAnchors; ++i) {
      if (!n.anchors[i] || !fit.X[i]) continue;
      if (!(depthInCamera(cam, *fit.X[i]) > 0)) return fit;
      px += (projectPointUnchecked(cam, *fit.X[i]) - *n.anchors[i]).norm();
      ++count;
    }
    if (count == 0) return fit;
    px /= count;
    if (px > o.maxErrorFraction * diagonal(cam) || px > o.maxErrorHeightFraction * n.heightPx) return fit;
    sum += px / diagonal(cam);
  }
  fit.ok = true;
  fit.errorFraction = sum / group.size();
  return fit;
}

// Head (or neck) to hip centre; fitGroup guarantees the neck and the hip centre.
std::pair<Eigen::Vector3d, Eigen::Vector3d> torsoAxis(const std::array<std::optional<Eigen::Vector3d>, kAnchors>& X) {
  return {X[0] ? *X[0] : *X[1], *X[3]};
}

// Closest distance between the segments [p0, p1] and [q0, q1].
double segmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                       const Eigen::Vector3d& q1) {
  const Eigen::Vector3d u = p1 - p0, v = q1 - q0, w = p0 - q0;
  const double a = u.dot(u), b = u.dot(v), c = v.dot(v), d = u.dot(w), e = v.dot(w);
  const double den = a * c - b * b;
  double s = den > 1e-12 * a * c ? std::clamp((b * e - c * d) / den, 0.0, 1.0) : 0.0;
  double t = c > 0 ? std::clamp((b * s + e) / c, 0.0, 1.0) : 0.0;
  // t clamped: s again for that t.
  s = a > 0 ? std::clamp((b * t - d) / a, 0.0, 1.0) : 0.0;
  return (p0 + s * u - (q0 + t * v)).norm();
}

bool inImage(const Camera& cam, const Eigen::Vector2d& p) {
  return cam.width <= 0 || cam.height <= 0 || (p.x() >= 0 && p.y() >= 0 && p.x() < cam.width && p.y() < cam.height);
}

// Two torso axes (head, or neck, to hip centre) that lie on each other in every view where both
// are in the image, in at least `minOverlapViews` views: one person fused twice from different
// views (two views agree by chance on parts of the same person, and depth along their rays is
// loose). Two people one behind the other overlap in the views along their line, not in views
// from around them.
bool overlapsInEveryView(const Rig& rig, const std::pair<Eigen::Vector3d, Eigen::Vector3d>& a,
                         const std::pair<Eigen::Vector3d, Eigen::Vector3d>& b, const AssociationOptions& o) {
  if (o.minOverlapViews <= 0) return false;
  int views = 0;
  for (const Camera& cam : rig.cameras) {
    const std::array<Eigen::Vector3d, 4> X = {a.first, a.second, b.first, b.second};
    std::array<Eigen::Vector3d, 4> x;
    bool inside = true;
    for (int i = 0; i < 4 && inside; ++i) {
      inside = depthInCamera(cam, X[i]) > 0;
      if (!inside) break;
      const Eigen::Vector2d p = projectPointUnchecked(cam, X[i]);
      inside = inImage(cam, p);
      x[i] = Eigen::Vector3d(p.x(), p.y(), 0.0);
    }
    if (!inside) continue;
    const double length = std::max((x[1] - x[0]).norm(), (x[3] - x[2]).norm());
    if (!(segmentDistance(x[0], x[1], x[2], x[3]) < o.maxOverlapTorsoFraction * length)) return false;
    ++views;
  }
  return views >= o.minOverlapViews;
}

// Ankles of standing and walking people (metres from the ankle plane), and how far a foot
// is from the point on the floor below the hip centre.
constexpr double kMaxAnkleBelowFloor = 0.15, kMaxAnkleAboveFloor = 0.5, kMaxFootFromHip = 0.8;
constexpr std::array<Joint, 4> kLegJoints = {Joint::RightKnee, Joint::RightAnkle, Joint::LeftKnee, Joint::LeftAnkle};

// One view's candidates of a person against the floor: the person's feet are on the floor below
// the hip centre. Candidates whose ankles (their midpoint: a left/right swap leaves it) are far
// from there leave; when none is near, or the feet are not in the image, the view keeps its
// candidates without legs.
void gateLegsByFloor(const Camera& cam, const FloorPlane& floor, double legTolerance, const PersonTrack& track,
                     ViewCandidates& candidates, std::vector<int>& members) {
  if (candidates.empty() || !track.anchors[1] || !track.anchors[3]) return;
  const Eigen::Vector3d hip = *track.anchors[3];
  const Eigen::Vector3d feet = hip - floor.height(hip) * floor.normal;
  const Eigen::Vector3d top = track.anchors[0] ? *track.anchors[0] : *track.anchors[1];
  bool visible = depthInCamera(cam, feet) > 0 && depthInCamera(cam, top) > 0;
  const Eigen::Vector2d f = projectPointUnchecked(cam, feet);
  visible = visible && inImage(cam, f);
  std::vector<int> near;
  if (visible) {
    const double tolerance = legTolerance * (projectPointUnchecked(cam, top) - f).norm();
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const Skeleton2D& s = candidates[i].skeleton;
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      int count = 0;
      for (Joint j : {Joint::RightAnkle, Joint::LeftAnkle})
        if (s.valid[static_cast<int>(j)]) {
          sum += s.joints[static_cast<int>(j)];
          ++count;
        }
      if (count > 0 && (sum / count - f).norm() <= tolerance) near.push_back(static_cast<int>(i));
    }
  }
  if (!near.empty()) {
    ViewCandidates kept;
    std::vector<int> keptMembers;
    for (int i : near) {
      kept.push_back(candidates[i]);
      keptMembers.push_back(members[i]);
    }
    candidates.swap(kept);
    members.swap(keptMembers);
    return;
  }
  for (auto& c : candidates)
    for (Joint j : kLegJoints) c.skeleton.valid[static_cast<int>(j)] = false;
}

// Feet stand on the floor (the plane of the ankles): an ankle that fusion could not triangulate
// (seen in one used view) or put under the floor or far above it is placed where the rays of the
// views that observe it meet the floor, near the person (below the hip centre); an ankle no
// view puts there is left out.
void placeAnklesOnFloor(const Rig& rig, const FloorPlane& floor, const PersonTrack& track, FusedPose& pose) {
  if (!track.anchors[3]) return;
  const Eigen::Vector3d hip = *track.anchors[3];
  const Eigen::Vector3d below = hip - floor.height(hip) * floor.normal;
  for (Joint joint : {Joint::RightAnkle, Joint::LeftAnkle}) {
    const int j = static_cast<int>(joint);
    if (pose.skeleton.valid[j]) {
      const double h = floor.height(pose.skeleton.joints[j]);
      if (h >= -kMaxAnkleBelowFloor && h <= kMaxAnkleAboveFloor) continue;
    }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (std::size_t v = 0; v < pose.viewCount(); ++v) {
      if (!pose.viewUsed[v] || !pose.observed[v].valid[j]) continue;
      const Camera& cam = rig.cameras[v];
      const Eigen::Vector3d c = cam.centre();
      const Eigen::Vector3d d = cam.R.transpose() * pixelToRay(cam, pose.observed[v].joints[j]);
      const double along = floor.normal.dot(d);
      if (std::abs(along) < 1e-9) continue;
      const double s = -floor.height(c) / along;
      if (!(s > 0)) continue;
      const Eigen::Vector3d X = c + s * d;
      if ((X - below).norm() > kMaxFootFromHip) continue;
      sum += X;
      ++count;
    }
    pose.skeleton.valid[j] = count > 0;
    for (std::size_t v = 0; v < pose.viewCount(); ++v) {
      pose.reprojected[v].valid[j] = false;
      pose.errorPx[v][j] = std::numeric_limits<double>::quiet_NaN();
    }
    if (count == 0) continue;
    const Eigen::Vector3d X = sum / count;
    pose.skeleton.joints[j] = X;
    for (std::size_t v = 0; v < pose.viewCount(); ++v) {
      const Camera& cam = rig.cameras[v];
      if (!(depthInCamera(cam, X) > 0)) continue;
      pose.reprojected[v].joints[j] = projectPointUnchecked(cam, X);
      pose.reprojected[v].valid[j] = true;
      if (pose.observed[v].valid[j]) pose.errorPx[v][j] = (pose.reprojected[v].joints[j] - pose.observed[v].joints[j]).norm();
    }
  }
}

// The person (index into `people`) whose triangulated stable points agree best with the
// candidate's in this view, within the association's tolerances (at least 3 of the 4 points);
// -1 when none does.
int closestAgreeingPerson(const Camera& cam, const Skeleton2D& s, const std::vector<PersonTrack>& people,
                          const AssociationOptions& o) {
  const Anchors a = anchorsOf(s);
  const Box box = jointBox(s);
  if (box.empty) return -1;
  double best = 1.0;
  int owner = -1;
  for (std::size_t p = 0; p < people.size(); ++p) {
    double px = 0.0;
    int count = 0;
    bool behind = false;
    for (int i = 0; i < kAnchors; ++i) {
      if (!a[i] || !people[p].anchors[i]) continue;
      if (!(depthInCamera(cam, *people[p].anchors[i]) > 0)) behind = true;
      px += (projectPointUnchecked(cam, *people[p].anchors[i]) - *a[i]).norm();
      ++count;
    }
    if (behind || count < 3) continue;
    px /= count;
    const double score =
        std::max(px / (o.maxErrorFraction * diagonal(cam)), px / (o.maxErrorHeightFraction * (box.y2 - box.y1)));
    if (score <= best) {
      best = score;
      owner = static_cast<int>(p);
    }
  }
  return owner;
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

int effectiveMinViews(const AssociationOptions& options, std::size_t cameras) {
  if (options.minViews > 0) return options.minViews;
  return cameras >= 4 ? 3 : 2;
}

std::vector<PersonTrack> associatePeople(const Rig& rig, const std::vector<ViewCandidates>& candidates,
                                         const std::vector<std::vector<PersonHypothesis>>& hypotheses,
                                         const AssociationOptions& o,
                                         const std::function<bool(const PersonTrack&)>& accept) {
  const std::size_t n = rig.cameras.size();
  if (candidates.size() != n || hypotheses.size() != n)
    throw Error("", "", "candidates", "expected one candidate list and one hypothesis list per camera");
  const int minViews = std::max(2, effectiveMinViews(o, n));
  const int confirmBelow = o.confirmBelowViews > 0 ? o.confirmBelowViews : n >= 4 ? 3 : 0;
  // People of two views are looked for after the others, where fewer are needed.
  const bool hiddenPairs = o.hiddenPairs && minViews > 2 && confirmBelow > 2;
  const int smallest = hiddenPairs ? 2 : minViews;
  std::vector<Node> nodes;
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t h = 0; h < hypotheses[v].size(); ++h) {
      const auto& seed = candidates[v][hypotheses[v][h].seed()].skeleton;
      const Box box = jointBox(seed);
      nodes.push_back({v, static_cast<int>(h), anchorsOf(seed), box.empty ? 0.0 : box.y2 - box.y1});
    }
  std::vector<std::vector<int>> byView(n);
  for (std::size_t i = 0; i < nodes.size(); ++i) byView[nodes[i].view].push_back(static_cast<int>(i));

  // Error of one node against triangulated anchors, in fractions of its tolerances (<= 1 agrees).
  auto agreement = [&](const GroupFit& fit, int node) {
    const Node& nd = nodes[node];
    const Camera& cam = rig.cameras[nd.view];
    double px = 0.0;
    int count = 0;
    for (int i = 0; i < kAnchors; ++i) {
      if (!nd.anchors[i] || !fit.X[i]) continue;
      if (!(depthInCamera(cam, *fit.X[i]) > 0)) return std::numeric_limits<double>::infinity();
      px += (projectPointUnchecked(cam, *fit.X[i]) - *nd.anchors[i]).norm();
      ++count;
    }
    if (count < 2) return std::numeric_limits<double>::infinity();
    px /= count;
    return std::max(px / (o.maxErrorFraction * diagonal(cam)), px / (o.maxErrorHeightFraction * nd.heightPx));
  };

  struct Proposal {
    std::vector<int> nodes;  // sorted
    GroupFit fit;
  };
  auto consistent = [&](const std::vector<int>& group) {
    return fitGroup(rig, nodes, group, o);
  };
  // Grows a group by the best agreeing hypothesis of every other view, best first.
  auto grow = [&](std::vector<int> group, GroupFit fit) {
    for (;;) {
      double bestScore = 1.0;
      int best = -1;
      for (std::size_t v = 0; v < n; ++v) {
        bool seen = false;
        for (int g : group) seen = seen || nodes[g].view == v;
        if (seen) continue;
        for (int c : byView[v]) {
          const double a = agreement(fit, c);
          if (a <= bestScore) {
            bestScore = a;
            best = c;
          }
        }
      }
      if (best < 0) break;
      std::vector<int> bigger = group;
      bigger.push_back(best);
      GroupFit f = consistent(bigger);
      if (!f.ok) break;
      group = std::move(bigger);
      fit = std::move(f);
    }
    std::sort(group.begin(), group.end());
    return Proposal{std::move(group), std::move(fit)};
  };

  std::vector<Proposal> proposals;
  for (std::size_t a = 0; a < nodes.size(); ++a)
    for (std::size_t b = a + 1; b < nodes.size(); ++b) {
      if (nodes[a].view == nodes[b].view) continue;
      const std::vector<int> pair = {static_cast<int>(a), static_cast<int>(b)};
      GroupFit fit = consistent(pair);
      if (!fit.ok) continue;
      Proposal p = grow(pair, std::move(fit));
      if (static_cast<int>(p.nodes.size()) < smallest) continue;
      bool known = false;
      for (const auto& q : proposals) known = known || q.nodes == p.nodes;
      if (!known) proposals.push_back(std::move(p));
    }

  // A person seen in few views of a larger rig: every other view where its torso is in the image
  // has a candidate on it (its torso axis within maxOverlapTorsoFraction of the torso's length
  // there). Two views agree by chance, e.g. on parts of one person, and such a "person" floats
  // beside the real one, where the other views see nobody. `strict` (people of two views among
  // people of three or more, hiddenPairs): the candidate must be one that no person taken holds,
  // or else a nearer person taken lies over it there (it is behind them), and at least one other
  // view must say so.
  // Per view and candidate: the node of the hypothesis it belongs to.
  std::vector<std::vector<int>> candidateNode(n);
  for (std::size_t v = 0; v < n; ++v) candidateNode[v].assign(candidates[v].size(), -1);
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (int c : hypotheses[nodes[i].view][nodes[i].hypothesis].members) candidateNode[nodes[i].view][c] = static_cast<int>(i);
  using Axis = std::pair<Eigen::Vector3d, Eigen::Vector3d>;
  auto confirmedByOtherViews = [&](const Proposal& p, const std::vector<Axis>& axes, const std::vector<bool>& taken,
                                   bool strict) {
    const auto axis = torsoAxis(p.fit.X);
    std::vector<bool> used(n, false);
    for (int g : p.nodes) used[nodes[g].view] = true;
    int evidence = 0;  // other views whose image it is in
    for (std::size_t v = 0; v < n; ++v) {
      if (used[v]) continue;
      const Camera& cam = rig.cameras[v];
      if (!(depthInCamera(cam, axis.first) > 0 && depthInCamera(cam, axis.second) > 0)) continue;
      const Eigen::Vector2d top = projectPointUnchecked(cam, axis.first), hip = projectPointUnchecked(cam, axis.second);
      if (!inImage(cam, top) || !inImage(cam, hip)) continue;
      const Eigen::Vector3d t3(top.x(), top.y(), 0.0), h3(hip.x(), hip.y(), 0.0);
      const double tolerance = 0.25 * (top - hip).norm();
      bool seen = false, seenFree = false;
      for (std::size_t c = 0; c < candidates[v].size(); ++c) {
        const Anchors a = anchorsOf(candidates[v][c].skeleton);
        const auto& ct = a[0] ? a[0] : a[1];
        if (!ct || !a[3]) continue;
        if (segmentDistance(t3, h3, Eigen::Vector3d(ct->x(), ct->y(), 0.0), Eigen::Vector3d(a[3]->x(), a[3]->y(), 0.0)) < tolerance) {
          seen = true;
          const int node = candidateNode[v][c];
          if (node < 0 || !taken[node]) seenFree = true;
        }
      }
      // Hidden: a nearer person's torso axis lies over its own (as overlapsInEveryView has it).
      bool hidden = false;
      const double depth = depthInCamera(cam, axis.second);
      for (const Axis& other : axes) {
        if (!(depthInCamera(cam, other.first) > 0 && depthInCamera(cam, other.second) > 0)) continue;
        if (!(depthInCamera(cam, other.second) < depth)) continue;
        const Eigen::Vector2d ot = projectPointUnchecked(cam, other.first), oh = projectPointUnchecked(cam, other.second);
        const double length = (ot - oh).norm();
        if (segmentDistance(t3, h3, Eigen::Vector3d(ot.x(), ot.y(), 0.0), Eigen::Vector3d(oh.x(), oh.y(), 0.0)) <
            o.maxOverlapTorsoFraction * length)
          hidden = true;
      }
      if (!(strict ? seenFree || hidden : seen)) return false;
      ++evidence;
    }
    return !strict || evidence > 0;
  };
  auto better = [](const Proposal& x, const Proposal& y) {
    return x.nodes.size() != y.nodes.size() ? x.nodes.size() > y.nodes.size()
                                            : x.fit.errorFraction < y.fit.errorFraction;
  };
  // The proposal's person, as `accept` sees it; its verdict kept, since fusing a proposal to
  // check it on the floor costs a search.
  std::map<std::vector<int>, bool> verdicts;
  auto trackOf = [&](const Proposal& p) {
    PersonTrack t;
    t.hypothesis.assign(n, -1);
    for (int g : p.nodes) t.hypothesis[nodes[g].view] = nodes[g].hypothesis;
    t.errorFraction = p.fit.errorFraction;
    t.anchors = p.fit.X;
    return t;
  };
  auto accepted = [&](const Proposal& p) {
    if (!accept) return true;
    const auto it = verdicts.find(p.nodes);
    if (it != verdicts.end()) return it->second;
    return verdicts[p.nodes] = accept(trackOf(p));
  };
  // Whether p may be taken next: not a person taken already, confirmed when seen in few views,
  // and accepted.
  auto admissible = [&](const Proposal& p, const std::vector<Axis>& axes, const std::vector<bool>& taken) {
    const auto axis = torsoAxis(p.fit.X);
    for (const auto& other : axes)
      if (segmentDistance(axis.first, axis.second, other.first, other.second) < o.minPersonDistance ||
          overlapsInEveryView(rig, axis, other, o))
        return false;
    if (static_cast<int>(p.nodes.size()) < confirmBelow &&
        !confirmedByOtherViews(p, axes, taken, static_cast<int>(p.nodes.size()) < minViews))
      return false;
    return accepted(p);
  };
  // The others lose the hypotheses just taken.
  auto without = [&](std::vector<Proposal> proposals, const std::vector<bool>& taken, int fewest) {
    std::vector<Proposal> rest;
    for (auto& q : proposals) {
      std::vector<int> kept;
      for (int g : q.nodes)
        if (!taken[g]) kept.push_back(g);
      if (static_cast<int>(kept.size()) < fewest) continue;
      if (kept.size() != q.nodes.size()) {
        q.fit = consistent(kept);
        if (!q.fit.ok) continue;
        q.nodes = std::move(kept);
      }
      bool known = false;
      for (const auto& r : rest) known = known || r.nodes == q.nodes;
      if (!known) rest.push_back(std::move(q));
    }
    return rest;
  };
  // Greedy: the best admissible proposal, then the best of what is left, until none is left.
  // With look-ahead, of the admissible proposals with as many views as the best one, the one
  // after which the plain greedy finds the most people is taken (the best of them on ties): the
  // best may take hypotheses that two others need, e.g. a partly hidden person's few good views
  // joined to a wrong view of her neighbour.
  std::function<std::vector<Proposal>(std::vector<Proposal>, std::vector<bool>, std::vector<Axis>, bool, int)> greedy =
      [&](std::vector<Proposal> proposals, std::vector<bool> taken, std::vector<Axis> axes, bool lookAhead, int fewest) {
        std::vector<Proposal> chosen;
        for (;;) {
          std::stable_sort(proposals.begin(), proposals.end(), better);
          std::size_t pick = proposals.size();
          std::size_t most = 0;
          std::vector<bool> refused(proposals.size(), false);  // never admissible again: dropped
          for (std::size_t i = 0; i < proposals.size(); ++i) {
            if (pick < proposals.size() && proposals[i].nodes.size() < proposals[pick].nodes.size()) break;
            if (!admissible(proposals[i], axes, taken)) {
              refused[i] = true;
              continue;
            }
            if (!lookAhead) {
              pick = i;
              break;
            }
            std::vector<bool> t = taken;
            for (int g : proposals[i].nodes) t[g] = true;
            std::vector<Proposal> rest;
            for (std::size_t j = 0; j < proposals.size(); ++j)
              if (j != i) rest.push_back(proposals[j]);
            std::vector<Axis> x = axes;
            x.push_back(torsoAxis(proposals[i].fit.X));
            const std::size_t people = 1 + greedy(without(std::move(rest), t, fewest), t, x, false, fewest).size();
            if (pick == proposals.size() || people > most) {
              pick = i;
              most = people;
            }
          }
          if (pick == proposals.size()) break;
          Proposal p = std::move(proposals[pick]);
          refused[pick] = true;
          std::vector<Proposal> left;
          for (std::size_t i = 0; i < proposals.size(); ++i)
            if (!refused[i]) left.push_back(std::move(proposals[i]));
          proposals = std::move(left);
          axes.push_back(torsoAxis(p.fit.X));
          for (int g : p.nodes) taken[g] = true;
          chosen.push_back(std::move(p));
          proposals = without(std::move(proposals), taken, fewest);
        }
        return chosen;
      };
  std::vector<Proposal> enough;
  for (const Proposal& p : proposals)
    if (static_cast<int>(p.nodes.size()) >= minViews) enough.push_back(p);
  std::vector<Proposal> chosen = greedy(std::move(enough), std::vector<bool>(nodes.size(), false), {}, o.lookAhead, minViews);
  if (hiddenPairs) {
    // Then people of two views among the hypotheses left, each one explained by every other
    // view that could see it: a free candidate on it there, or a nearer person over it.
    std::vector<bool> taken(nodes.size(), false);
    std::vector<Axis> axes;
    for (const Proposal& p : chosen) {
      for (int g : p.nodes) taken[g] = true;
      axes.push_back(torsoAxis(p.fit.X));
    }
    for (Proposal& p : greedy(without(proposals, taken, 2), taken, axes, false, 2)) chosen.push_back(std::move(p));
  }
  std::vector<PersonTrack> out;
  for (const Proposal& p : chosen) out.push_back(trackOf(p));
  std::stable_sort(out.begin(), out.end(), [](const PersonTrack& a, const PersonTrack& b) {
    return a.viewCount() != b.viewCount() ? a.viewCount() > b.viewCount() : a.errorFraction < b.errorFraction;
  });
  return out;
}

namespace {

// Fuses one person from its candidates per view (indices into the views' full lists) and, with
// a floor, checks that it stands on it. nullopt when refused. A person of fewer views than the
// association asks for (hiddenPairs) must stand on legs of its own: two views agree by chance on
// an upper body too, whose legs the floor's gate leaves out and whose ankles it would put on the
// floor.
std::optional<FusedPerson> fusePerson(const Rig& rig, const std::vector<ViewCandidates>& candidates,
                                      const PersonTrack& track, std::vector<std::vector<int>> members,
                                      const FrameSetFusionOptions& options) {
  const std::size_t n = rig.cameras.size();
  FusedPerson p;
  p.track = track;
  p.candidates.resize(n);
  p.members = std::move(members);
  for (std::size_t v = 0; v < n; ++v)
    for (int c : p.members[v]) p.candidates[v].push_back(candidates[v][c]);
  if (options.floor)
    for (std::size_t v = 0; v < n; ++v) gateLegsByFloor(rig.cameras[v], *options.floor, options.legTolerance, p.track, p.candidates[v], p.members[v]);
  p.pose = fusePose(rig, p.candidates, options.fusion);
  // Report choices as indices of the full per-view lists.
  for (std::size_t v = 0; v < n; ++v)
    if (p.pose.chosen[v].index >= 0) p.pose.chosen[v].index = p.members[v][p.pose.chosen[v].index];
  if (options.floor) {
    if (options.rejectImplausible && track.viewCount() < effectiveMinViews(options.association, n) &&
        std::none_of(kLegJoints.begin(), kLegJoints.end(), [&](Joint j) { return p.pose.skeleton.valid[static_cast<int>(j)]; }))
      return std::nullopt;
    placeAnklesOnFloor(rig, *options.floor, p.track, p.pose);
    if (options.rejectImplausible && !standsPlausibly(*options.floor, p.pose.skeleton, options.stance)) return std::nullopt;
  }
  return p;
}

}  // namespace

std::vector<FusedPerson> fuseFrameSet(const Rig& rig, const std::vector<ViewCandidates>& candidates,
                                      const FrameSetFusionOptions& options) {
  const std::size_t n = rig.cameras.size();
  if (candidates.size() != n)
    throw Error("", "", "candidates",
                "expected candidates for " + std::to_string(n) + " cameras but got " + std::to_string(candidates.size()));
  std::vector<std::vector<PersonHypothesis>> hypotheses(n);
  for (std::size_t v = 0; v < n; ++v) hypotheses[v] = groupCandidates(candidates[v], options.grouping);
  auto hypothesisMembers = [&](const PersonTrack& t) {
    std::vector<std::vector<int>> m(n);
    for (std::size_t v = 0; v < n; ++v)
      if (t.hypothesis[v] >= 0) m[v] = hypotheses[v][t.hypothesis[v]].members;
    return m;
  };
  // With a floor, a proposal that does not stand on it takes nothing, so its hypotheses stay
  // free for the others.
  std::function<bool(const PersonTrack&)> stands;
  if (options.floor && options.rejectImplausible)
    stands = [&](const PersonTrack& t) { return fusePerson(rig, candidates, t, hypothesisMembers(t), options).has_value(); };
  AssociationOptions association = options.association;
  association.lookAhead = association.lookAhead && options.floor && options.rejectImplausible;
  // Two views are enough only where the floor can refuse what they agree on by chance.
  association.hiddenPairs = association.hiddenPairs && options.floor && options.rejectImplausible;
  const auto tracks = associatePeople(rig, candidates, hypotheses, association, stands);
  // Per view and person: candidate indices (hypothesis members first, then regathered ones).
  std::vector<std::vector<std::vector<int>>> members;
  for (const auto& t : tracks) members.push_back(hypothesisMembers(t));
  if (options.regather) {
    for (std::size_t v = 0; v < n; ++v) {
      std::vector<bool> member(candidates[v].size(), false);
      for (const auto& m : members)
        for (int c : m[v]) member[c] = true;
      for (std::size_t c = 0; c < candidates[v].size(); ++c) {
        if (member[c]) continue;
        const int owner = closestAgreeingPerson(rig.cameras[v], candidates[v][c].skeleton, tracks, options.association);
        if (owner >= 0) members[owner][v].push_back(static_cast<int>(c));
      }
    }
    // Best score first, as fusion's top-k expects.
    for (auto& m : members)
      for (std::size_t v = 0; v < n; ++v)
        std::stable_sort(m[v].begin(), m[v].end(),
                         [&](int x, int y) { return candidates[v][x].score > candidates[v][y].score; });
  }
  std::vector<FusedPerson> people;
  for (std::size_t t = 0; t < tracks.size(); ++t)
    if (auto p = fusePerson(rig, candidates, tracks[t], std::move(members[t]), options)) people.push_back(std::move(*p));
  return people;
}

}  // namespace mvreid
