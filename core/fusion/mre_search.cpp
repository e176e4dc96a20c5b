#include "fusion/mre_search.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <optional>
#include <thread>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "geometry/projection.hpp"
#include "geometry/triangulation.hpp"
#include "util/error.hpp"
#include "util/progress.hpp"

namespace mvreid {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The symmetric 4x4 normal matrix of one joint as its upper triangle, row by row: the search adds
// millions of them and ten doubles are all it needs.
constexpr int kPacked = 10;
using PackedNormal = std::array<double, kPacked>;
constexpr int kRowStart[4] = {0, 4, 7, 9};  // packed index of (i, i)

inline double packedAt(const double* A, int i, int j) {
  if (i > j) std::swap(i, j);
  return A[kRowStart[i] + j - i];
}

// Pinhole projection K [R | t] of a view without distortion, or the camera itself otherwise.
struct ViewProjection {
  double P[3][4] = {};
  const Camera* camera = nullptr;
  bool distorted = false;

  Eigen::Vector2d operator()(const Eigen::Vector3d& X) const {
    if (distorted) return projectPointUnchecked(*camera, X);
    const double w = P[2][0] * X[0] + P[2][1] * X[1] + P[2][2] * X[2] + P[2][3];
    return {(P[0][0] * X[0] + P[0][1] * X[1] + P[0][2] * X[2] + P[0][3]) / w,
            (P[1][0] * X[0] + P[1][1] * X[1] + P[1][2] * X[2] + P[1][3]) / w};
  }
};

double smallestSingularValue2(const Eigen::Matrix2d& M) {
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(M);
  return svd.singularValues()(1);
}

// Precomputed data of one problem: per active view, candidate and joint the pixel, the
// triangulation term C^T C of its unit ray, and its world ray for the bound.
struct Problem {
  const Rig* rig = nullptr;
  std::vector<std::size_t> views;  // rig camera of each active view
  std::vector<int> counts;         // candidates per active view
  int m = 0;                       // active views
  std::vector<ViewProjection> projection;
  // Flattened [view][candidate][joint].
  std::vector<std::vector<PackedNormal>> Q;
  std::vector<std::vector<Eigen::Vector2d>> pixel;
  std::vector<std::vector<char>> valid;
  std::vector<std::vector<Eigen::Vector3d>> worldRay;

  std::size_t at(int c, int j) const { return static_cast<std::size_t>(c) * kJointCount + j; }
};

Problem buildProblem(const Rig& rig, const std::vector<std::vector<Skeleton2D>>& perView) {
  if (perView.size() != rig.cameras.size())
    throw Error("", "", "candidates",
                "expected candidates for " + std::to_string(rig.cameras.size()) + " cameras but got " +
                    std::to_string(perView.size()));
  Problem p;
  p.rig = &rig;
  for (std::size_t v = 0; v < perView.size(); ++v)
    if (!perView[v].empty()) p.views.push_back(v);
  p.m = static_cast<int>(p.views.size());
  p.Q.resize(p.m);
  p.projection.resize(p.m);
  p.pixel.resize(p.m);
  p.valid.resize(p.m);
  p.worldRay.resize(p.m);
  for (int a = 0; a < p.m; ++a) {
    const Camera& cam = rig.cameras[p.views[a]];
    const Matrix34d pose = cam.extrinsics();
    ViewProjection& proj = p.projection[a];
    proj.camera = &cam;
    proj.distorted = cam.hasDistortion();
    const Matrix34d P = cam.K * pose;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) proj.P[r][c] = P(r, c);
    const auto& cands = perView[p.views[a]];
    p.counts.push_back(static_cast<int>(cands.size()));
    const std::size_t size = cands.size() * kJointCount;
    p.Q[a].assign(size, PackedNormal{});
    p.pixel[a].assign(size, Eigen::Vector2d::Zero());
    p.valid[a].assign(size, 0);
    p.worldRay[a].assign(size, Eigen::Vector3d::Zero());
    for (std::size_t c = 0; c < cands.size(); ++c)
      for (int j = 0; j < kJointCount; ++j) {
        if (!cands[c].valid[j] || !cands[c].joints[j].allFinite()) continue;
        const std::size_t i = p.at(static_cast<int>(c), j);
        const Eigen::Vector3d ray = pixelToRay(cam, cands[c].joints[j]);
        if (!ray.allFinite()) continue;
        // Same arithmetic as TriangulationNormal::add, so sums match triangulateSkeletons.
        TriangulationNormal single;
        single.add(pose, ray);
        for (int r = 0, q = 0; r < 4; ++r)
          for (int c = r; c < 4; ++c) p.Q[a][i][q++] = single.A(r, c);
        p.pixel[a][i] = cands[c].joints[j];
        p.valid[a][i] = 1;
        p.worldRay[a][i] = cam.R.transpose() * ray;
      }
  }
  return p;
}

// The eigenvector of the smallest eigenvalue of A = [B b; b^T c], as TriangulationNormal::solve
// finds it, without the 4x4 eigen decomposition (the search solves millions of these): with
// y = (X, 1), alternate X = -(B - lambda I)^-1 b and lambda = the Rayleigh quotient of y, from the
// affine solution (lambda = 0). A fixed point is an eigenpair with B - lambda I positive definite;
// by interlacing only the smallest eigenvalue of A lies below every eigenvalue of B, so it is the
// wanted one. Settles in 2-3 steps when the rays nearly meet; otherwise the eigen decomposition.
std::optional<Eigen::Vector3d> solveNormal(const double* A) {
  // Packed upper triangle: a00 a01 a02 a03 a11 a12 a13 a22 a23 a33.
  const double scale = A[0] + A[4] + A[7] + A[9];
  if (!(scale > 0) || !std::isfinite(scale)) return std::nullopt;
  double lambda = 0.0, x0 = 0.0, x1 = 0.0, x2 = 0.0;
  for (int it = 0; it < 8; ++it) {
    // Cholesky of B - lambda I.
    const double b00 = A[0] - lambda;
    if (!(b00 > 0)) break;
    const double l00 = std::sqrt(b00), i00 = 1.0 / l00;
    const double l10 = A[1] * i00, l20 = A[2] * i00;
    const double d11 = A[4] - lambda - l10 * l10;
    if (!(d11 > 0)) break;
    const double i11 = 1.0 / std::sqrt(d11);
    const double l21 = (A[5] - l20 * l10) * i11;
    const double d22 = A[7] - lambda - l20 * l20 - l21 * l21;
    if (!(d22 > 0)) break;
    const double i22 = 1.0 / std::sqrt(d22);
    const double z0 = -A[3] * i00, z1 = (-A[6] - l10 * z0) * i11, z2 = (-A[8] - l20 * z0 - l21 * z1) * i22;
    const double y2 = z2 * i22, y1 = (z1 - l21 * y2) * i11, y0 = (z0 - l10 * y1 - l20 * y2) * i00;
    const double norm2 = y0 * y0 + y1 * y1 + y2 * y2 + 1.0;
    if (!(norm2 < 1e24)) return std::nullopt;  // a point at infinity, as the eigen solver rejects it
    const double num = y0 * (A[0] * y0 + A[1] * y1 + A[2] * y2 + A[3]) + y1 * (A[1] * y0 + A[4] * y1 + A[5] * y2 + A[6]) +
                       y2 * (A[2] * y0 + A[5] * y1 + A[7] * y2 + A[8]) + (A[3] * y0 + A[6] * y1 + A[8] * y2 + A[9]);
    const double next = num / norm2;
    const double change = (y0 - x0) * (y0 - x0) + (y1 - x1) * (y1 - x1) + (y2 - x2) * (y2 - x2);
    x0 = y0;
    x1 = y1;
    x2 = y2;
    if (it >= 1 && std::abs(next - lambda) <= 1e-15 * scale && change <= 1e-24 * norm2) return Eigen::Vector3d(x0, x1, x2);
    lambda = next;
  }
  TriangulationNormal normal;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) normal.A(i, j) = packedAt(A, i, j);
  return normal.solve();
}

// Error of one joint given its accumulated normal matrix and the chosen candidates (views with
// choice -1 are not assigned).
double jointError(const Problem& p, const std::vector<int>& choice, int j, const double* A, int observers) {
  if (observers < 2) return 0.0;
  const auto X = solveNormal(A);
  if (!X) return kFailedJointPenaltyPx * observers;
  double e = 0.0;
  for (int a = 0; a < p.m; ++a) {
    if (choice[a] < 0) continue;
    const std::size_t i = p.at(choice[a], j);
    if (!p.valid[a][i]) continue;
    e += (p.projection[a](*X) - p.pixel[a][i]).norm();
  }
  return e;
}

// The objective of a tuple; views with choice -1 are left out (a partial tuple).
double tupleObjective(const Problem& p, const std::vector<int>& choice) {
  double total = 0.0;
  for (int j = 0; j < kJointCount; ++j) {
    PackedNormal A{};
    int observers = 0;
    for (int a = 0; a < p.m; ++a) {
      if (choice[a] < 0) continue;
      const std::size_t i = p.at(choice[a], j);
      if (!p.valid[a][i]) continue;
      for (int q = 0; q < kPacked; ++q) A[q] += p.Q[a][i][q];
      ++observers;
    }
    total += jointError(p, choice, j, A.data(), observers);
  }
  return total;
}

// Tuples between two looks at the cancel flag: microseconds of work each.
constexpr std::size_t kCancelCheckInterval = 4096;

bool cancelRequested(const std::atomic<bool>* cancel) { return cancel && cancel->load(std::memory_order_relaxed); }

// Ties go to the lexicographically smaller tuple, as in brute force, whichever search finds it.
bool better(double value, const std::vector<int>& choice, double than, const std::vector<int>& thanChoice) {
  return value < than || (value == than && choice < thanChoice);
}

MreSearchResult bruteForce(const Problem& p, const std::atomic<bool>* cancel) {
  MreSearchResult r;
  std::vector<int> choice(p.m, 0);
  r.objectivePx = kInf;
  std::vector<int> best = choice;
  while (true) {
    const double e = tupleObjective(p, choice);
    if (++r.evaluated % kCancelCheckInterval == 0 && cancelRequested(cancel)) throw Cancelled();
    if (e < r.objectivePx) {
      r.objectivePx = e;
      best = choice;
    }
    int a = p.m - 1;
    while (a >= 0 && ++choice[a] == p.counts[a]) choice[a--] = 0;
    if (a < 0) break;
  }
  r.choice = best;
  return r;
}

// Branch and bound; see the header for the bound.
class PrunedSearch {
public:
  explicit PrunedSearch(const Problem& p) : p_(p), m_(p.m) {
    std::vector<double> g(m_);
    for (int a = 0; a < m_; ++a) g[a] = pixelsPerRadianLowerBound(p.rig->cameras[p.views[a]]);
    pairIndex_.assign(m_ * m_, -1);
    for (int a = 0; a < m_; ++a)
      for (int b = a + 1; b < m_; ++b) {
        pairIndex_[a * m_ + b] = static_cast<int>(pairs_.size());
        pairs_.push_back({a, b});
      }
    // Raw per-joint pair bounds m_ab,j(ca, cb).
    const std::size_t P = pairs_.size();
    jointBound_.resize(P);
    pairBound_.resize(P);
    for (std::size_t q = 0; q < P; ++q) {
      const auto [a, b] = pairs_[q];
      const Eigen::Vector3d Ca = p.rig->cameras[p.views[a]].centre();
      const Eigen::Vector3d Cb = p.rig->cameras[p.views[b]].centre();
      const double baselineLength = (Cb - Ca).norm();
      const Eigen::Vector3d base = baselineLength > 0 ? Eigen::Vector3d((Cb - Ca) / baselineLength) : Eigen::Vector3d::Zero();
      const int ka = p.counts[a], kb = p.counts[b];
      jointBound_[q].assign(static_cast<std::size_t>(ka) * kb * kJointCount, 0.0);
      for (int ca = 0; ca < ka; ++ca)
        for (int cb = 0; cb < kb; ++cb)
          for (int j = 0; j < kJointCount; ++j) {
            const std::size_t ia = p.at(ca, j), ib = p.at(cb, j);
            if (!p.valid[a][ia] || !p.valid[b][ib] || baselineLength == 0) continue;
            const Eigen::Vector3d& ra = p.worldRay[a][ia];
            const Eigen::Vector3d& rb = p.worldRay[b][ib];
            const double det = std::abs(ra.cross(rb).dot(base));
            const double sa = ra.cross(base).norm(), sb = rb.cross(base).norm();
            double lb = 0.0;
            if (det > 0 && sa > 0 && sb > 0)
              lb = std::min(g[b] * std::asin(std::min(1.0, det / sa)), g[a] * std::asin(std::min(1.0, det / sb)));
            // A hair below the closed form so rounding can never cut the optimum.
            jointBound_[q][(static_cast<std::size_t>(ca) * kb + cb) * kJointCount + j] =
                std::max(0.0, lb * (1.0 - 1e-9) - 1e-9);
          }
    }
    // Pair weights lambda_ab,j (a fractional matching per joint: the weights of every view sum to
    // at most 1, see the header), then the weighted bounds and their sums over the joints.
    const auto lambda = pairWeights();
    for (std::size_t q = 0; q < P; ++q) {
      const int ka = p.counts[pairs_[q].first], kb = p.counts[pairs_[q].second];
      pairBound_[q].assign(static_cast<std::size_t>(ka) * kb, 0.0);
      for (std::size_t ab = 0; ab < pairBound_[q].size(); ++ab) {
        double sum = 0.0;
        for (int j = 0; j < kJointCount; ++j) sum += jointBound_[q][ab * kJointCount + j] *= lambda[q][j];
        pairBound_[q][ab] = sum;
      }
    }
    // S_b[c] = sum over later views b' of min over their candidates of M_bb'(c, .).
    suffix_.resize(m_);
    for (int b = 0; b < m_; ++b) {
      suffix_[b].assign(p.counts[b], 0.0);
      for (int b2 = b + 1; b2 < m_; ++b2) {
        const int q = pairIndex_[b * m_ + b2];
        const int k2 = p.counts[b2];
        for (int c = 0; c < p.counts[b]; ++c) {
          double mn = kInf;
          for (int c2 = 0; c2 < k2; ++c2) mn = std::min(mn, pairBound_[q][static_cast<std::size_t>(c) * k2 + c2]);
          suffix_[b][c] += mn;
        }
      }
    }
    acc_.assign(m_ + 1, std::vector<std::vector<double>>(m_));
    for (int d = 0; d <= m_; ++d)
      for (int b = 0; b < m_; ++b) acc_[d][b].assign(p.counts[b], 0.0);
    normals_.assign(m_ + 1, std::vector<PackedNormal>(kJointCount, PackedNormal{}));
    observers_.assign(m_ + 1, std::vector<int>(kJointCount, 0));
    choice_.assign(m_, 0);
    order_.resize(m_);
    jointAcc_.assign(m_ + 1, PerJoint<double>{});
  }

  // One worker's share: the candidates of the first view at positions worker, worker + workers,
  // ... of their bound order. `shared` is the smallest objective any worker has found so far;
  // pruning against it stays exact because it is the value of a real tuple.
  // A set `cancel` makes every worker unwind; the caller throws.
  // Returns the smallest bound of what this worker left open, or the value of its best tuple
  // when it left nothing open: with a leaf budget (set, exhausted) a proven lower bound of the
  // minimum over its share.
  double run(int worker, int workers, std::atomic<double>* shared, const std::atomic<bool>* cancel) {
    worker_ = worker;
    workers_ = workers;
    shared_ = shared;
    cancel_ = cancel;
    return std::min(dfs(0, 0.0), bestValue_);
  }
  bool stopped() const { return stopped_; }
  // After this many leaves no subtree is entered any more (0: no limit).
  void setLeafBudget(std::size_t leaves) { budget_ = leaves; }
  bool exhausted() const { return exhausted_; }
  // A real tuple to prune against from the start (the fast search's answer).
  void setIncumbent(const std::vector<int>& choice, double value) {
    best_ = choice;
    bestValue_ = value;
  }

  // A good tuple first (coordinate descent from the best-score tuple) so the bound bites early.
  void initialUpperBound() {
    std::vector<int> c(m_, 0);
    double value = tupleObjective(p_, c);
    ++evaluated_;
    for (int round = 0; round < 4; ++round) {
      bool improved = false;
      for (int a = 0; a < m_; ++a) {
        const int keep = c[a];
        int bestC = keep;
        for (int x = 0; x < p_.counts[a]; ++x) {
          if (x == keep) continue;
          c[a] = x;
          const double e = tupleObjective(p_, c);
          ++evaluated_;
          if (e < value) {
            value = e;
            bestC = x;
            improved = true;
          }
        }
        c[a] = bestC;
      }
      if (!improved) break;
    }
    best_ = c;
    bestValue_ = value;
  }

  MreSearchResult result() const {
    MreSearchResult r;
    r.choice = best_;
    r.objectivePx = bestValue_;
    r.evaluated = evaluated_;
    return r;
  }
  void resetEvaluated() { evaluated_ = 0; }

private:
  double incumbent() const {
    return shared_ ? std::min(bestValue_, shared_->load(std::memory_order_relaxed)) : bestValue_;
  }

  // Per joint, weights with sum_b lambda_ab <= 1 for every view a: first w_ab / max(W_a, W_b)
  // (w_ab: the pair's mean raw bound over candidates, W_a = sum_b w_ab), then the leftover of
  // both views given to the pairs in order of decreasing w_ab. Any such weights keep the bound
  // valid; informative pairs (epipolar lines across the errors) get more of each view.
  std::vector<PerJoint<double>> pairWeights() const {
    const std::size_t P = pairs_.size();
    std::vector<PerJoint<double>> lambda(P);
    for (int j = 0; j < kJointCount; ++j) {
      std::vector<double> w(P, 0.0), W(m_, 0.0), used(m_, 0.0);
      for (std::size_t q = 0; q < P; ++q) {
        const auto& row = jointBound_[q];
        double sum = 0.0;
        for (std::size_t i = j; i < row.size(); i += kJointCount) sum += row[i];
        w[q] = sum / static_cast<double>(row.size() / kJointCount);
        W[pairs_[q].first] += w[q];
        W[pairs_[q].second] += w[q];
      }
      for (std::size_t q = 0; q < P; ++q) {
        const auto [a, b] = pairs_[q];
        const double l = w[q] > 0 ? w[q] / std::max(W[a], W[b]) : 0.0;
        lambda[q][j] = l;
        used[a] += l;
        used[b] += l;
      }
      std::vector<std::size_t> order(P);
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return w[x] > w[y]; });
      for (std::size_t q : order) {
        const auto [a, b] = pairs_[q];
        const double extra = std::max(0.0, std::min(1.0 - used[a], 1.0 - used[b]));
        lambda[q][j] += extra;
        used[a] += extra;
        used[b] += extra;
      }
      // Rounding of the sums above must never let a view count more than once.
      for (std::size_t q = 0; q < P; ++q) lambda[q][j] *= 1.0 - 1e-12;
    }
    return lambda;
  }

  // Returns a lower bound of every tuple below (the minimum over what it evaluated and the
  // bounds of what it pruned or, with the budget exhausted, left unvisited).
  double dfs(int d, double assigned) {
    if (stopped_) return kInf;
    if (d == m_) return leaf();
    double lower = kInf;
    const int k = p_.counts[d];
    const auto& accD = acc_[d][d];
    std::vector<int>& order = order_[d];
    order.resize(k);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int x, int y) {
      return accD[x] + suffix_[d][x] < accD[y] + suffix_[d][y];
    });
    for (std::size_t position = 0; position < order.size(); ++position) {
      if (stopped_) return lower;
      if (d == 0 && static_cast<int>(position % workers_) != worker_) continue;
      const int c = order[position];
      const double assignedNext = assigned + accD[c];
      // Mixed pairs (d, b) move into the accumulators of the later views.
      double bound = assignedNext;
      for (int b = d + 1; b < m_; ++b) {
        const auto& prev = acc_[d][b];
        auto& next = acc_[d + 1][b];
        const int kb = p_.counts[b];
        const int q = pairIndex_[d * m_ + b];
        const double* row = &pairBound_[q][static_cast<std::size_t>(c) * kb];
        double mn = kInf;
        for (int cb = 0; cb < kb; ++cb) {
          next[cb] = prev[cb] + row[cb];
          mn = std::min(mn, next[cb] + suffix_[b][cb]);
        }
        bound += mn;
      }
      if (bound > incumbent() || exhausted_) {
        lower = std::min(lower, bound);
        continue;
      }
      choice_[d] = c;
      // Per-joint bounds of the pairs within the assigned views, for the leaf's early cut.
      PerJoint<double>& jb = jointAcc_[d + 1];
      jb = jointAcc_[d];
      for (int a = 0; a < d; ++a) {
        const int q = pairIndex_[a * m_ + d];
        const double* row = &jointBound_[q][(static_cast<std::size_t>(choice_[a]) * k + c) * kJointCount];
        for (int j = 0; j < kJointCount; ++j) jb[j] += row[j];
      }
      for (int j = 0; j < kJointCount; ++j) {
        const std::size_t i = p_.at(c, j);
        if (p_.valid[d][i]) {
          for (int q = 0; q < kPacked; ++q) normals_[d + 1][j][q] = normals_[d][j][q] + p_.Q[d][i][q];
          observers_[d + 1][j] = observers_[d][j] + 1;
        } else {
          normals_[d + 1][j] = normals_[d][j];
          observers_[d + 1][j] = observers_[d][j];
        }
      }
      lower = std::min(lower, dfs(d + 1, assignedNext));
    }
    return lower;
  }

  double leaf() {
    if (++evaluated_ % kCancelCheckInterval == 0 && cancelRequested(cancel_)) {
      stopped_ = true;
      return kInf;
    }
    if (budget_ && evaluated_ >= budget_) exhausted_ = true;
    // Per-joint bounds of this tuple let the exact evaluation stop as soon as it cannot win.
    const PerJoint<double>& jb = jointAcc_[m_];
    double remaining = 0.0;
    for (int j = 0; j < kJointCount; ++j) remaining += jb[j];
    // Joints with the largest bound first: the cut comes after fewer eigen solves.
    std::array<int, kJointCount> order;
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return jb[a] > jb[b]; });
    double value = 0.0;
    for (int j : order) {
      value += jointError(p_, choice_, j, normals_[m_][j].data(), observers_[m_][j]);
      remaining -= jb[j];
      // Still a lower bound of the tuple's value: the bounds hold per joint.
      if (value + std::max(0.0, remaining) > incumbent()) return value + std::max(0.0, remaining);
    }
    if (better(value, choice_, bestValue_, best_)) {
      bestValue_ = value;
      best_ = choice_;
      if (shared_) {
        double seen = shared_->load(std::memory_order_relaxed);
        while (value < seen && !shared_->compare_exchange_weak(seen, value, std::memory_order_relaxed)) {
        }
      }
    }
    return value;
  }

  const Problem& p_;
  int m_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<int> pairIndex_;
  std::vector<std::vector<double>> jointBound_;  // [pair][(ca*kb+cb)*14 + j]
  std::vector<std::vector<double>> pairBound_;   // [pair][ca*kb+cb], summed over joints
  std::vector<std::vector<double>> suffix_;      // [view][candidate]
  std::vector<std::vector<std::vector<double>>> acc_;  // [depth][view][candidate]
  std::vector<std::vector<PackedNormal>> normals_;  // [depth][joint]
  std::vector<std::vector<int>> observers_;            // [depth][joint]
  std::vector<PerJoint<double>> jointAcc_;  // [depth]: per joint, pair bounds of the assigned views
  std::vector<std::vector<int>> order_;  // [depth]: candidates in the order they are tried
  std::vector<int> choice_, best_;
  double bestValue_ = kInf;
  std::size_t evaluated_ = 0;
  int worker_ = 0, workers_ = 1;
  std::atomic<double>* shared_ = nullptr;
  const std::atomic<bool>* cancel_ = nullptr;
  bool stopped_ = false;
  std::size_t budget_ = 0;
  bool exhausted_ = false;
};

// Below this many tuples a second thread costs more than it saves.
constexpr std::size_t kParallelTuples = 20000;

// The exact search, from `start` (a real tuple) instead of its own first tuple when given. With
// a leaf budget (0: none) it runs on one thread, so that what it visits within the budget, and
// the bound it proves, do not depend on timing. The result is certified when the smallest bound
// left open is not below its objective.
MreSearchResult prunedSearch(const Problem& p, int threads, std::size_t total, const std::atomic<bool>* cancel,
                             const MreSearchResult* start = nullptr, std::size_t leafBudget = 0) {
  PrunedSearch first(p);
  if (start)
    first.setIncumbent(start->choice, start->objectivePx);
  else
    first.initialUpperBound();
  const int workers = total >= kParallelTuples && !leafBudget ? std::clamp(threads, 1, std::max(1, p.counts[0])) : 1;
  first.setLeafBudget(leafBudget);
  std::vector<PrunedSearch> others(workers - 1, first);
  for (auto& o : others) o.resetEvaluated();
  std::atomic<double> shared{first.result().objectivePx};
  std::atomic<double>* sharedIncumbent = workers > 1 ? &shared : nullptr;
  std::vector<double> lower(workers, kInf);
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w)
    pool.emplace_back([&, w] { lower[w] = others[w - 1].run(w, workers, sharedIncumbent, cancel); });
  lower[0] = first.run(0, workers, sharedIncumbent, cancel);
  for (auto& t : pool) t.join();
  // Exceptions stay on this thread: the workers only stop.
  if (first.stopped() || std::any_of(others.begin(), others.end(), [](const PrunedSearch& o) { return o.stopped(); }))
    throw Cancelled();
  MreSearchResult r = first.result();
  for (const auto& o : others) {
    const MreSearchResult x = o.result();
    if (better(x.objectivePx, x.choice, r.objectivePx, r.choice)) {
      r.choice = x.choice;
      r.objectivePx = x.objectivePx;
    }
    r.evaluated += x.evaluated;
  }
  const double bound = *std::min_element(lower.begin(), lower.end());
  r.certified = !(bound < r.objectivePx);
  r.lowerBoundPx = r.certified ? r.objectivePx : bound;
  r.strategy = MreSearchMode::Pruned;
  return r;
}

// Counts the tuples whose error is computed and looks at the cancel flag now and then; a
// worker thread only stops (the caller throws).
struct TupleEvaluator {
  const Problem& p;
  const std::atomic<bool>* cancel = nullptr;
  std::size_t evaluated = 0;
  bool stopped = false;

  double operator()(const std::vector<int>& choice) {
    if (++evaluated % kCancelCheckInterval == 0 && cancelRequested(cancel)) stopped = true;
    return tupleObjective(p, choice);
  }
};

struct Tuple {
  std::vector<int> choice;
  double value = kInf;
};

bool better(const Tuple& x, const Tuple& than) { return better(x.value, x.choice, than.value, than.choice); }

// Seeds of the fast search: per view pair the candidate pair with the smallest two-view error,
// the `beam` best pairs (value, then views, as tie-break).
std::vector<Tuple> pairSeeds(TupleEvaluator& eval, int beam) {
  const Problem& p = eval.p;
  std::vector<Tuple> seeds;
  std::vector<int> choice(p.m, -1);
  for (int a = 0; a < p.m && !eval.stopped; ++a)
    for (int b = a + 1; b < p.m; ++b) {
      Tuple best;
      for (int ca = 0; ca < p.counts[a]; ++ca)
        for (int cb = 0; cb < p.counts[b]; ++cb) {
          choice[a] = ca;
          choice[b] = cb;
          const Tuple t{choice, eval(choice)};
          if (better(t, best)) best = t;
        }
      choice[a] = choice[b] = -1;
      seeds.push_back(std::move(best));
    }
  std::stable_sort(seeds.begin(), seeds.end(), [](const Tuple& x, const Tuple& y) { return x.value < y.value; });
  if (static_cast<int>(seeds.size()) > beam) seeds.resize(beam);
  return seeds;
}

// Adds the unassigned view and candidate that raise the error least until every view has one.
void grow(TupleEvaluator& eval, Tuple& t) {
  const Problem& p = eval.p;
  while (!eval.stopped) {
    int bestView = -1, bestCandidate = -1;
    double bestValue = kInf;
    for (int v = 0; v < p.m; ++v) {
      if (t.choice[v] >= 0) continue;
      for (int c = 0; c < p.counts[v]; ++c) {
        t.choice[v] = c;
        const double e = eval(t.choice);
        if (e < bestValue || bestView < 0) {
          bestValue = e;
          bestView = v;
          bestCandidate = c;
        }
      }
      t.choice[v] = -1;
    }
    if (bestView < 0) return;
    t.choice[bestView] = bestCandidate;
    t.value = bestValue;
  }
}

// Changes one view's candidate at a time (the best change per view) until no change helps.
void improveByOneView(TupleEvaluator& eval, Tuple& t) {
  const Problem& p = eval.p;
  for (bool moved = true; moved && !eval.stopped;) {
    moved = false;
    for (int v = 0; v < p.m; ++v) {
      Tuple best = t;
      Tuple trial = t;
      for (int c = 0; c < p.counts[v]; ++c) {
        if (c == t.choice[v]) continue;
        trial.choice[v] = c;
        trial.value = eval(trial.choice);
        if (better(trial, best)) best = trial;
      }
      if (best.choice != t.choice) {
        t = std::move(best);
        moved = true;
      }
    }
  }
}

// The problem restricted to some candidates per view (`keep[a]`, ascending, so that ties still go
// to the lexicographically smallest tuple of the full problem).
Problem restrictProblem(const Problem& p, const std::vector<std::vector<int>>& keep) {
  Problem r;
  r.rig = p.rig;
  r.views = p.views;
  r.m = p.m;
  r.projection = p.projection;
  r.Q.resize(p.m);
  r.pixel.resize(p.m);
  r.valid.resize(p.m);
  r.worldRay.resize(p.m);
  for (int a = 0; a < p.m; ++a) {
    r.counts.push_back(static_cast<int>(keep[a].size()));
    for (int c : keep[a]) {
      const auto from = static_cast<std::ptrdiff_t>(p.at(c, 0)), to = from + kJointCount;
      r.Q[a].insert(r.Q[a].end(), p.Q[a].begin() + from, p.Q[a].begin() + to);
      r.pixel[a].insert(r.pixel[a].end(), p.pixel[a].begin() + from, p.pixel[a].begin() + to);
      r.valid[a].insert(r.valid[a].end(), p.valid[a].begin() + from, p.valid[a].begin() + to);
      r.worldRay[a].insert(r.worldRay[a].end(), p.worldRay[a].begin() + from, p.worldRay[a].begin() + to);
    }
  }
  return r;
}

// Tuples of the neighbourhood searched exactly around a local optimum.
constexpr std::size_t kNeighbourhoodTuples = 40000;

// Moves of several views at once that single changes cannot reach. Around `t` (a local optimum
// of single changes) every view keeps its candidate and gains the alternatives whose single
// change costs least, cheapest first over all views, while the product of the counts stays
// within kNeighbourhoodTuples; that space is searched exactly, then single changes again, until
// it holds nothing better. Returns the tuples the exact searches evaluated.
std::size_t improveInNeighbourhood(TupleEvaluator& eval, Tuple& t, int threads) {
  const Problem& p = eval.p;
  std::size_t evaluated = 0;
  while (!eval.stopped) {
    struct Alternative {
      double cost;
      int view, candidate;
    };
    std::vector<Alternative> alternatives;
    Tuple trial = t;
    for (int v = 0; v < p.m; ++v) {
      for (int c = 0; c < p.counts[v]; ++c) {
        if (c == t.choice[v]) continue;
        trial.choice[v] = c;
        alternatives.push_back({eval(trial.choice), v, c});
      }
      trial.choice[v] = t.choice[v];
    }
    std::stable_sort(alternatives.begin(), alternatives.end(),
                     [](const Alternative& x, const Alternative& y) { return x.cost < y.cost; });
    std::vector<std::vector<int>> keep(p.m);
    for (int v = 0; v < p.m; ++v) keep[v].push_back(t.choice[v]);
    double space = 1.0;
    for (const Alternative& a : alternatives) {
      const double size = static_cast<double>(keep[a.view].size());
      if (space / size * (size + 1) > static_cast<double>(kNeighbourhoodTuples)) continue;
      space = space / size * (size + 1);
      keep[a.view].push_back(a.candidate);
    }
    if (space < 2) break;
    MreSearchResult start;
    start.objectivePx = t.value;
    for (int v = 0; v < p.m; ++v) {
      std::sort(keep[v].begin(), keep[v].end());
      start.choice.push_back(static_cast<int>(std::find(keep[v].begin(), keep[v].end(), t.choice[v]) - keep[v].begin()));
    }
    const MreSearchResult found =
        prunedSearch(restrictProblem(p, keep), threads, static_cast<std::size_t>(space), eval.cancel, &start);
    evaluated += found.evaluated;
    Tuple next;
    next.value = found.objectivePx;
    for (int v = 0; v < p.m; ++v) next.choice.push_back(keep[v][found.choice[v]]);
    if (!better(next, t)) break;
    t = std::move(next);
    improveByOneView(eval, t);
  }
  return evaluated;
}

// Seeds kept by the fast search, and the leaves the exact search gets to certify its answer:
// enough to settle spaces of some ten thousand tuples, a few milliseconds on large rigs, where
// the pair bound (about half the true error) leaves the gap open at any affordable budget.
constexpr int kFastBeam = 8;
constexpr std::size_t kCertifyLeaves = 10000;

// The fast search (see the header); its seeds are shared among the threads.
MreSearchResult fastSearch(const Problem& p, int threads, std::size_t total, const std::atomic<bool>* cancel) {
  TupleEvaluator seedEval{p, cancel};
  const std::vector<Tuple> seeds = pairSeeds(seedEval, kFastBeam);
  if (seedEval.stopped) throw Cancelled();
  const int workers = std::clamp(threads, 1, static_cast<int>(seeds.size()));
  std::vector<TupleEvaluator> evals(workers, TupleEvaluator{p, cancel});
  std::vector<Tuple> found(workers);
  auto work = [&](int w) {
    for (std::size_t s = w; s < seeds.size(); s += workers) {
      Tuple t = seeds[s];
      grow(evals[w], t);
      improveByOneView(evals[w], t);
      if (better(t, found[w])) found[w] = std::move(t);
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
  Tuple best;
  std::size_t evaluated = seedEval.evaluated;
  for (int w = 0; w < workers; ++w) {
    if (evals[w].stopped) throw Cancelled();
    if (better(found[w], best)) best = found[w];
    evaluated += evals[w].evaluated;
  }
  TupleEvaluator finalEval{p, cancel};
  evaluated += improveInNeighbourhood(finalEval, best, threads);
  if (finalEval.stopped) throw Cancelled();
  evaluated += finalEval.evaluated;

  MreSearchResult start;
  start.choice = best.choice;
  start.objectivePx = best.value;
  MreSearchResult r = prunedSearch(p, threads, total, cancel, &start, kCertifyLeaves);
  r.evaluated += evaluated;
  r.strategy = MreSearchMode::Fast;
  return r;
}

}  // namespace

std::string_view mreSearchModeName(MreSearchMode mode) {
  switch (mode) {
    case MreSearchMode::BruteForce: return "brute_force";
    case MreSearchMode::Pruned: return "exact";
    case MreSearchMode::Fast: return "fast";
    case MreSearchMode::Auto: return "auto";
  }
  return "exact";
}

MreSearchMode mreSearchModeFromName(std::string_view name, const std::string& field) {
  for (MreSearchMode m : {MreSearchMode::BruteForce, MreSearchMode::Pruned, MreSearchMode::Fast, MreSearchMode::Auto})
    if (name == mreSearchModeName(m)) return m;
  if (name == "pruned") return MreSearchMode::Pruned;  // the exact search's name in older results
  throw Error("", "", field, "expected exact, fast or auto, got \"" + std::string(name) + "\"");
}

namespace {

double computePixelsPerRadianLowerBound(const Camera& camera) {
  Eigen::Matrix2d K2;
  K2 << camera.K(0, 0), camera.K(0, 1), 0.0, camera.K(1, 1);
  double g = smallestSingularValue2(K2);
  if (!camera.hasDistortion() || camera.width <= 0 || camera.height <= 0) return g;
  // Smallest stretch of the distortion over the image plus a margin of a quarter on each side.
  double stretch = 1.0;
  const int steps = 24;
  for (int iy = 0; iy <= steps; ++iy)
    for (int ix = 0; ix <= steps; ++ix) {
      const Eigen::Vector2d px(camera.width * (-0.25 + 1.5 * ix / steps), camera.height * (-0.25 + 1.5 * iy / steps));
      const Eigen::Vector2d n = pixelToNormalized(camera, px);
      const double h = 1e-6;
      Eigen::Matrix2d J;
      J.col(0) = (distortNormalized(n + Eigen::Vector2d(h, 0), camera.distortion) -
                  distortNormalized(n - Eigen::Vector2d(h, 0), camera.distortion)) / (2 * h);
      J.col(1) = (distortNormalized(n + Eigen::Vector2d(0, h), camera.distortion) -
                  distortNormalized(n - Eigen::Vector2d(0, h), camera.distortion)) / (2 * h);
      if (J.allFinite()) stretch = std::min(stretch, smallestSingularValue2(J));
    }
  return g * std::max(0.0, stretch) * 0.9;
}

// The bound depends on the intrinsics only, and takes 625 undistortions to compute: computed
// once per intrinsics in a process (every search of a run asks for the same few cameras).
struct Intrinsics {
  int width, height;
  Eigen::Matrix3d K;
  std::vector<double> distortion;
  bool operator==(const Intrinsics& o) const {
    return width == o.width && height == o.height && K == o.K && distortion == o.distortion;
  }
};

}  // namespace

double pixelsPerRadianLowerBound(const Camera& camera) {
  static std::mutex mutex;
  static std::vector<std::pair<Intrinsics, double>> known;
  const Intrinsics key{camera.width, camera.height, camera.K, camera.distortion};
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [k, g] : known)
      if (k == key) return g;
  }
  const double g = computePixelsPerRadianLowerBound(camera);
  std::lock_guard<std::mutex> lock(mutex);
  if (known.size() >= 256) known.clear();  // a bound on what a long-lived studio keeps
  known.emplace_back(key, g);
  return g;
}

MreSearchResult searchMinimumReprojectionError(const Rig& rig, const std::vector<std::vector<Skeleton2D>>& perView,
                                               MreSearchMode mode, int threads, const std::atomic<bool>* cancel) {
  const Problem p = buildProblem(rig, perView);
  MreSearchResult r;
  r.total = p.m ? 1 : 0;
  for (int k : p.counts) r.total *= static_cast<std::size_t>(k);
  if (mode == MreSearchMode::Auto) mode = r.total <= kAutoExactTuples ? MreSearchMode::Pruned : MreSearchMode::Fast;
  if (cancelRequested(cancel)) throw Cancelled();
  MreSearchResult inner;
  if (p.m < 2) {
    // Nothing to triangulate: every view keeps its best candidate.
    inner.choice.assign(p.m, 0);
    inner.objectivePx = 0.0;
    inner.evaluated = p.m ? 1 : 0;
  } else if (mode == MreSearchMode::BruteForce) {
    inner = bruteForce(p, cancel);
    inner.lowerBoundPx = inner.objectivePx;
  } else if (mode == MreSearchMode::Fast) {
    inner = fastSearch(p, threads, r.total, cancel);
  } else {
    inner = prunedSearch(p, threads, r.total, cancel);
  }
  r.objectivePx = inner.objectivePx;
  r.evaluated = inner.evaluated;
  r.strategy = mode;
  r.certified = inner.certified;
  r.lowerBoundPx = inner.certified ? inner.objectivePx : inner.lowerBoundPx;
  r.choice.assign(perView.size(), -1);
  for (int a = 0; a < p.m; ++a) r.choice[p.views[a]] = inner.choice[a];
  return r;
}

double reprojectionObjective(const Rig& rig, const std::vector<std::vector<Skeleton2D>>& perView,
                             const std::vector<int>& choice) {
  if (choice.size() != perView.size()) throw Error("", "", "choice", "expected one index per view");
  std::vector<std::vector<Skeleton2D>> chosen(perView.size());
  for (std::size_t v = 0; v < perView.size(); ++v) {
    if (choice[v] < 0) continue;
    if (choice[v] >= static_cast<int>(perView[v].size())) throw Error("", "", "choice", "index outside the candidates");
    chosen[v].push_back(perView[v][choice[v]]);
  }
  const Problem p = buildProblem(rig, chosen);
  if (p.m < 2) return 0.0;
  return tupleObjective(p, std::vector<int>(p.m, 0));
}

}  // namespace mvreid
