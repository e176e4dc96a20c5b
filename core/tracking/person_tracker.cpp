#include "tracking/person_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "util/median.hpp"

namespace mvreid {
namespace {

// The speed is taken over the last half second: long enough to average the joints' noise (a
// centimetre over a 60th of a second is 0.6 m/s), short enough to follow a turn.
constexpr double kVelocityWindowSeconds = 0.5;

// The centre of the torso (head, neck, shoulders, hips), or of every joint when none of those is
// there.
std::optional<Eigen::Vector3d> bodyCentre(const Skeleton3D& s) {
  for (const bool torsoOnly : {true, false}) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    if (torsoOnly) {
      for (int j : stableJoints())
        if (s.valid[j]) sum += s.joints[j], ++n;
    } else {
      for (int j = 0; j < kJointCount; ++j)
        if (s.valid[j]) sum += s.joints[j], ++n;
    }
    if (n > 0) return sum / n;
  }
  return std::nullopt;
}

}  // namespace

std::vector<int> minimumCostAssignment(const std::vector<std::vector<double>>& cost, double maxCost) {
  const int rows = static_cast<int>(cost.size());
  const int cols = rows ? static_cast<int>(cost.front().size()) : 0;
  std::vector<int> assigned(rows, -1);
  if (rows == 0 || cols == 0) return assigned;
  // Square, with pairs that may not be assigned at a cost above every allowed total.
  const int n = std::max(rows, cols);
  double finiteMax = 0.0;
  for (const auto& row : cost)
    for (double c : row)
      if (c <= maxCost && std::isfinite(c)) finiteMax = std::max(finiteMax, std::abs(c));
  const double forbidden = (finiteMax + 1.0) * (n + 1);
  auto at = [&](int i, int j) {
    if (i >= rows || j >= cols) return forbidden;
    const double c = cost[i][j];
    return c <= maxCost && std::isfinite(c) ? c : forbidden;
  };
  // Potentials u (rows), v (columns); p[j] the row matched to column j (1-based, 0 = none).
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0);
  std::vector<int> p(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(n + 1, std::numeric_limits<double>::infinity());
    std::vector<bool> used(n + 1, false);
    do {
      used[j0] = true;
      const int i0 = p[j0];
      double delta = std::numeric_limits<double>::infinity();
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = at(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  for (int j = 1; j <= n; ++j) {
    const int i = p[j] - 1;
    if (i < rows && j - 1 < cols && at(i, j - 1) < forbidden) assigned[i] = j - 1;
  }
  return assigned;
}

Skeleton3D predictSkeleton(const Skeleton3D& last, const Eigen::Vector3d& velocity, double seconds) {
  Skeleton3D out = last;
  for (int j = 0; j < kJointCount; ++j)
    if (out.valid[j]) out.joints[j] += velocity * seconds;
  return out;
}

double skeletonDistance(const Skeleton3D& a, const Skeleton3D& b) {
  std::vector<double> d;
  for (int j = 0; j < kJointCount; ++j)
    if (a.valid[j] && b.valid[j]) d.push_back((a.joints[j] - b.joints[j]).norm());
  if (d.size() < 3) return std::numeric_limits<double>::infinity();
  return median(std::move(d));
}

Eigen::Vector3d PersonTracker::Track::velocity() const {
  if (centres.size() < 2) return Eigen::Vector3d::Zero();
  const auto& [t1, c1] = centres.back();
  const auto& [t0, c0] = centres.front();
  return t1 > t0 ? Eigen::Vector3d((c1 - c0) / (t1 - t0)) : Eigen::Vector3d::Zero();
}

PersonTracker::PersonTracker(const TrackingOptions& options) : options_(options) {}

std::vector<int> PersonTracker::update(int step, double time, const std::vector<Skeleton3D>& people) {
  // Tracks unseen for more than maxGap frame-sets are closed.
  std::erase_if(open_, [&](const Track& t) { return step - t.lastStep - 1 > options_.maxGap; });

  std::vector<std::vector<double>> cost(people.size(), std::vector<double>(open_.size()));
  for (std::size_t i = 0; i < people.size(); ++i)
    for (std::size_t k = 0; k < open_.size(); ++k) {
      const Track& t = open_[k];
      const double dt = std::max(0.0, time - t.lastTime);
      const double d = skeletonDistance(people[i], predictSkeleton(t.last, t.velocity(), dt));
      cost[i][k] = d <= options_.gateMetres + options_.maxSpeed * dt ? d : std::numeric_limits<double>::infinity();
    }
  const std::vector<int> match = minimumCostAssignment(cost);

  std::vector<int> ids(people.size());
  for (std::size_t i = 0; i < people.size(); ++i) {
    Track* t = nullptr;
    if (match[i] >= 0) {
      t = &open_[match[i]];
    } else {
      Track fresh;
      fresh.id = nextId_++;
      open_.push_back(std::move(fresh));
      t = &open_.back();
    }
    ids[i] = t->id;
    t->lastStep = step;
    t->lastTime = time;
    t->last = people[i];
    if (const auto c = bodyCentre(people[i])) {
      t->centres.emplace_back(time, *c);
      while (t->centres.size() > 2 && time - t->centres.front().first > kVelocityWindowSeconds) t->centres.pop_front();
    }
  }
  return ids;
}

}  // namespace mvreid
