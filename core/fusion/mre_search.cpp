#include "fusion/mre_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "geometry/projection.hpp"
#include "geometry/triangulation.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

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
  // Flattened [view][candidate][joint].
  std::vector<std::vector<Eigen::Matrix4d>> Q;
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
  p.pixel.resize(p.m);
  p.valid.resize(p.m);
  p.worldRay.resize(p.m);
  for (int a = 0; a < p.m; ++a) {
    const Camera& cam = rig.cameras[p.views[a]];
    const Matrix34d pose = cam.extrinsics();
    const auto& cands = perView[p.views[a]];
    p.counts.push_back(static_cast<int>(cands.size()));
    const std::size_t size = cands.size() * kJointCount;
    p.Q[a].assign(size, Eigen::Matrix4d::Zero());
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
        p.Q[a][i] = single.A;
        p.pixel[a][i] = cands[c].joints[j];
        p.valid[a][i] = 1;
        p.worldRay[a][i] = cam.R.transpose() * ray;
      }
  }
  return p;
}

// The null vector of the normal matrix, as TriangulationNormal::solve finds it, but by inverse
// iteration from the affine solution (X_4 = 1): the search solves millions of these and the
// smallest eigenvalue is well separated whenever the rays nearly meet. Falls back to the
// eigen decomposition when the iteration does not settle.
std::optional<Eigen::Vector3d> solveNormal(const Eigen::Matrix4d& A) {
  const double scale = A.trace();
  if (!(scale > 0) || !std::isfinite(scale)) return std::nullopt;
  // Cholesky of A + eps I by hand: Eigen's generic LLT is several times slower at this size.
  double L[4][4] = {};
  bool ok = true;
  for (int i = 0; i < 4 && ok; ++i)
    for (int j = 0; j <= i; ++j) {
      double sum = A(i, j) + (i == j ? 1e-13 * scale : 0.0);
      for (int q = 0; q < j; ++q) sum -= L[i][q] * L[j][q];
      if (i == j) {
        if (!(sum > 0)) {
          ok = false;
          break;
        }
        L[i][i] = std::sqrt(sum);
      } else {
        L[i][j] = sum / L[j][j];
      }
    }
  if (ok) {
    double y[4] = {0, 0, 0, 1}, prev[4] = {0, 0, 0, 1};
    for (int it = 0; it < 12; ++it) {
      double z[4];
      for (int i = 0; i < 4; ++i) {
        double sum = y[i];
        for (int q = 0; q < i; ++q) sum -= L[i][q] * z[q];
        z[i] = sum / L[i][i];
      }
      for (int i = 3; i >= 0; --i) {
        double sum = z[i];
        for (int q = i + 1; q < 4; ++q) sum -= L[q][i] * y[q];
        y[i] = sum / L[i][i];
      }
      const double norm = std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2] + y[3] * y[3]);
      if (!(norm > 0) || !std::isfinite(norm)) break;
      double dot = 0.0;
      for (int i = 0; i < 4; ++i) dot += (y[i] /= norm) * prev[i];
      if (dot < 0)
        for (double& v : y) v = -v;
      double change = 0.0;
      for (int i = 0; i < 4; ++i) change += (y[i] - prev[i]) * (y[i] - prev[i]);
      for (int i = 0; i < 4; ++i) prev[i] = y[i];
      if (it >= 1 && change < 1e-22) {
        if (!(std::abs(y[3]) > 1e-12)) return std::nullopt;
        const Eigen::Vector3d p(y[0] / y[3], y[1] / y[3], y[2] / y[3]);
        if (!p.allFinite()) return std::nullopt;
        return p;
      }
    }
  }
  TriangulationNormal normal;
  normal.A = A;
  return normal.solve();
}

// Error of one joint given its accumulated normal matrix and the chosen candidates.
double jointError(const Problem& p, const std::vector<int>& choice, int j, const Eigen::Matrix4d& A, int observers) {
  if (observers < 2) return 0.0;
  const auto X = solveNormal(A);
  if (!X) return kFailedJointPenaltyPx * observers;
  double e = 0.0;
  for (int a = 0; a < p.m; ++a) {
    const std::size_t i = p.at(choice[a], j);
    if (!p.valid[a][i]) continue;
    e += (projectPointUnchecked(p.rig->cameras[p.views[a]], *X) - p.pixel[a][i]).norm();
  }
  return e;
}

double fullObjective(const Problem& p, const std::vector<int>& choice) {
  double total = 0.0;
  for (int j = 0; j < kJointCount; ++j) {
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    int observers = 0;
    for (int a = 0; a < p.m; ++a) {
      const std::size_t i = p.at(choice[a], j);
      if (!p.valid[a][i]) continue;
      A += p.Q[a][i];
      ++observers;
    }
    total += jointError(p, choice, j, A, observers);
  }
  return total;
}

MreSearchResult bruteForce(const Problem& p) {
  MreSearchResult r;
  std::vector<int> choice(p.m, 0);
  r.objectivePx = kInf;
  std::vector<int> best = choice;
  while (true) {
    const double e = fullObjective(p, choice);
    ++r.evaluated;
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
    scale_ = 1.0 / (m_ - 1);
    std::vector<double> g(m_);
    for (int a = 0; a < m_; ++a) g[a] = pixelsPerRadianLowerBound(p.rig->cameras[p.views[a]]);
    pairIndex_.assign(m_ * m_, -1);
    for (int a = 0; a < m_; ++a)
      for (int b = a + 1; b < m_; ++b) {
        pairIndex_[a * m_ + b] = static_cast<int>(pairs_.size());
        pairs_.push_back({a, b});
      }
    jointBound_.resize(pairs_.size());
    pairBound_.resize(pairs_.size());
    for (std::size_t q = 0; q < pairs_.size(); ++q) {
      const auto [a, b] = pairs_[q];
      const Eigen::Vector3d Ca = p.rig->cameras[p.views[a]].centre();
      const Eigen::Vector3d Cb = p.rig->cameras[p.views[b]].centre();
      const double baselineLength = (Cb - Ca).norm();
      const Eigen::Vector3d base = baselineLength > 0 ? Eigen::Vector3d((Cb - Ca) / baselineLength) : Eigen::Vector3d::Zero();
      const int ka = p.counts[a], kb = p.counts[b];
      jointBound_[q].assign(static_cast<std::size_t>(ka) * kb * kJointCount, 0.0);
      pairBound_[q].assign(static_cast<std::size_t>(ka) * kb, 0.0);
      for (int ca = 0; ca < ka; ++ca)
        for (int cb = 0; cb < kb; ++cb) {
          double sum = 0.0;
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
            lb = std::max(0.0, lb * (1.0 - 1e-9) - 1e-9);
            jointBound_[q][(static_cast<std::size_t>(ca) * kb + cb) * kJointCount + j] = lb;
            sum += lb;
          }
          pairBound_[q][static_cast<std::size_t>(ca) * kb + cb] = sum;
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
    normals_.assign(m_ + 1, std::vector<Eigen::Matrix4d>(kJointCount, Eigen::Matrix4d::Zero()));
    observers_.assign(m_ + 1, std::vector<int>(kJointCount, 0));
    choice_.assign(m_, 0);
  }

  MreSearchResult run() {
    MreSearchResult r;
    initialUpperBound();
    dfs(0, 0.0);
    r.choice = best_;
    r.objectivePx = bestValue_;
    r.evaluated = evaluated_;
    return r;
  }

private:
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

  double pair(int a, int ca, int b, int cb) const {
    const int q = pairIndex_[a * m_ + b];
    return pairBound_[q][static_cast<std::size_t>(ca) * p_.counts[b] + cb];
  }

  void dfs(int d, double assigned) {
    if (d == m_) {
      leaf();
      return;
    }
    const int k = p_.counts[d];
    const auto& accD = acc_[d][d];
    std::vector<int> order(k);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int x, int y) {
      return accD[x] + suffix_[d][x] < accD[y] + suffix_[d][y];
    });
    for (int c : order) {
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
      if (bound * scale_ > bestValue_) continue;
      choice_[d] = c;
      for (int j = 0; j < kJointCount; ++j) {
        const std::size_t i = p_.at(c, j);
        if (p_.valid[d][i]) {
          normals_[d + 1][j] = normals_[d][j] + p_.Q[d][i];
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
    ++evaluated_;
    // Per-joint bounds of this tuple let the exact evaluation stop as soon as it cannot win.
    PerJoint<double> jb{};
    double remaining = 0.0;
    for (std::size_t q = 0; q < pairs_.size(); ++q) {
      const auto [a, b] = pairs_[q];
      const double* row =
          &jointBound_[q][(static_cast<std::size_t>(choice_[a]) * p_.counts[b] + choice_[b]) * kJointCount];
      for (int j = 0; j < kJointCount; ++j) jb[j] += row[j];
    }
    for (int j = 0; j < kJointCount; ++j) {
      jb[j] *= scale_;
      remaining += jb[j];
    }
    // Joints with the largest bound first: the cut comes after fewer eigen solves.
    std::array<int, kJointCount> order;
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return jb[a] > jb[b]; });
    double value = 0.0;
    for (int j : order) {
      value += jointError(p_, choice_, j, normals_[m_][j], observers_[m_][j]);
      remaining -= jb[j];
      if (value + std::max(0.0, remaining) > bestValue_) return;
    }
    if (value < bestValue_) {
      bestValue_ = value;
      best_ = choice_;
    }
  }

  const Problem& p_;
  int m_;
  double scale_ = 1.0;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<int> pairIndex_;
  std::vector<std::vector<double>> jointBound_;  // [pair][(ca*kb+cb)*14 + j]
  std::vector<std::vector<double>> pairBound_;   // [pair][ca*kb+cb], summed over joints
  std::vector<std::vector<double>> suffix_;      // [view][candidate]
  std::vector<std::vector<std::vector<double>>> acc_;  // [depth][view][candidate]
  std::vector<std::vector<Eigen::Matrix4d>> normals_;  // [depth][joint]
  std::vector<std::vector<int>> observers_;            // [depth][joint]
  std::vector<int> choice_, best_;
  double bestValue_ = kInf;
  std::size_t evaluated_ = 0;
};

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
                                               MreSearchMode mode) {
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
    inner = bruteForce(p);
  } else {
    inner = PrunedSearch(p).run();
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
