#include "fusion/mre_search.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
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

// Error of one joint given its accumulated normal matrix and the chosen candidates.
double jointError(const Problem& p, const std::vector<int>& choice, int j, const double* A, int observers) {
  if (observers < 2) return 0.0;
  const auto X = solveNormal(A);
  if (!X) return kFailedJointPenaltyPx * observers;
  double e = 0.0;
  for (int a = 0; a < p.m; ++a) {
    const std::size_t i = p.at(choice[a], j);
    if (!p.valid[a][i]) continue;
    e += (p.projection[a](*X) - p.pixel[a][i]).norm();
  }
  return e;
}

double fullObjective(const Problem& p, const std::vector<int>& choice) {
  double total = 0.0;
  for (int j = 0; j < kJointCount; ++j) {
    PackedNormal A{};
    int observers = 0;
    for (int a = 0; a < p.m; ++a) {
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

MreSearchResult bruteForce(const Problem& p, const std::atomic<bool>* cancel) {
  MreSearchResult r;
  std::vector<int> choice(p.m, 0);
  r.objectivePx = kInf;
  std::vector<int> best = choice;
  while (true) {
    const double e = fullObjective(p, choice);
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
  void run(int worker, int workers, std::atomic<double>* shared, const std::atomic<bool>* cancel) {
    worker_ = worker;
    workers_ = workers;
    shared_ = shared;
    cancel_ = cancel;
    dfs(0, 0.0);
  }
  bool stopped() const { return stopped_; }

  // A good tuple first (coordinate descent from the best-score tuple) so the bound bites early.
  void initialUpperBound() {
    std::vector<int> c(m_, 0);
    double value = fullObjective(p_, c);
    ++evaluated_;
    for (int round = 0; round < 4; ++round) {
      bool improved = false;
      for (int a = 0; a < m_; ++a) {
        const int keep = c[a];
        int bestC = keep;
        for (int x = 0; x < p_.counts[a]; ++x) {
          if (x == keep) continue;
          c[a] = x;
          const double e = fullObjective(p_, c);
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

  // Ties go to the lexicographically smaller tuple, as in brute force, whichever worker finds it.
  static bool better(double value, const std::vector<int>& choice, double than, const std::vector<int>& thanChoice) {
    return value < than || (value == than && choice < thanChoice);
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

  void dfs(int d, double assigned) {
    if (stopped_) return;
    if (d == m_) {
      leaf();
      return;
    }
    const int k = p_.counts[d];
    const auto& accD = acc_[d][d];
    std::vector<int>& order = order_[d];
    order.resize(k);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int x, int y) {
      return accD[x] + suffix_[d][x] < accD[y] + suffix_[d][y];
    });
    for (std::size_t position = 0; position < order.size(); ++position) {
      if (stopped_) return;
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
      if (bound > incumbent()) continue;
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
      dfs(d + 1, assignedNext);
    }
  }

  void leaf() {
    if (++evaluated_ % kCancelCheckInterval == 0 && cancelRequested(cancel_)) {
      stopped_ = true;
      return;
    }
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
      if (value + std::max(0.0, remaining) > incumbent()) return;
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
};

// Below this many tuples a second thread costs more than it saves.
constexpr std::size_t kParallelTuples = 20000;

MreSearchResult prunedSearch(const Problem& p, int threads, std::size_t total, const std::atomic<bool>* cancel) {
  PrunedSearch first(p);
  first.initialUpperBound();
  const int workers = total >= kParallelTuples ? std::clamp(threads, 1, std::max(1, p.counts[0])) : 1;
  if (workers == 1) {
    first.run(0, 1, nullptr, cancel);
    if (first.stopped()) throw Cancelled();
    return first.result();
  }
  std::atomic<double> shared{first.result().objectivePx};
  std::vector<PrunedSearch> others(workers - 1, first);
  for (auto& o : others) o.resetEvaluated();
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back([&, w] { others[w - 1].run(w, workers, &shared, cancel); });
  first.run(0, workers, &shared, cancel);
  for (auto& t : pool) t.join();
  // Exceptions stay on this thread: the workers only stop.
  if (first.stopped() || std::any_of(others.begin(), others.end(), [](const PrunedSearch& o) { return o.stopped(); }))
    throw Cancelled();
  MreSearchResult r = first.result();
  for (const auto& o : others) {
    const MreSearchResult x = o.result();
    if (PrunedSearch::better(x.objectivePx, x.choice, r.objectivePx, r.choice)) {
      r.choice = x.choice;
      r.objectivePx = x.objectivePx;
    }
    r.evaluated += x.evaluated;
  }
  return r;
}

}  // namespace

double pixelsPerRadianLowerBound(const Camera& camera) {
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

MreSearchResult searchMinimumReprojectionError(const Rig& rig, const std::vector<std::vector<Skeleton2D>>& perView,
                                               MreSearchMode mode, int threads, const std::atomic<bool>* cancel) {
  const Problem p = buildProblem(rig, perView);
  MreSearchResult r;
  r.total = p.m ? 1 : 0;
  for (int k : p.counts) r.total *= static_cast<std::size_t>(k);
  MreSearchResult inner;
  if (p.m < 2) {
    // Nothing to triangulate: every view keeps its best candidate.
    inner.choice.assign(p.m, 0);
    inner.objectivePx = 0.0;
    inner.evaluated = p.m ? 1 : 0;
  } else if (mode == MreSearchMode::BruteForce) {
    inner = bruteForce(p, cancel);
  } else {
    inner = prunedSearch(p, threads, r.total, cancel);
  }
  r.objectivePx = inner.objectivePx;
  r.evaluated = inner.evaluated;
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
  return fullObjective(p, std::vector<int>(p.m, 0));
}

}  // namespace mvreid
