#include "tracking/bone_length_prior.hpp"

#include <cmath>

#include <Eigen/Cholesky>

#include "geometry/projection.hpp"

namespace mvreid {
namespace {

constexpr double kHuber = 3.0;  // in units of pixelScale
constexpr int kMaxIterations = 30;

struct Term {
  enum Kind { Observation, Bone } kind;
  int a = -1, b = -1;   // parameter blocks (joint slots)
  std::size_t view = 0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double weight = 1.0;  // confidence (observations)
  double length = 0.0;  // bones
};

class PriorProblem {
public:
  PriorProblem(const Rig& rig, const FusedPose& pose, const BonePrior& prior) : rig_(rig), prior_(prior) {
    slot_.fill(-1);
    // Parameters: the joints that observations fix; the others stay as they are.
    for (int j = 0; j < kJointCount; ++j) {
      if (!pose.skeleton.valid[j]) continue;
      bool observed = false;
      for (std::size_t v = 0; v < pose.viewCount() && v < rig.cameras.size(); ++v)
        if (pose.triangulates(v, j) && pose.observed[v].confidence[j] > 0.0) {
          if (!observed) {
            slot_[j] = static_cast<int>(joints_.size());
            joints_.push_back(j);
            observed = true;
          }
          terms_.push_back({Term::Observation, slot_[j], -1, v, pose.observed[v].joints[j], pose.observed[v].confidence[j], 0});
        }
    }
    const auto& bones = skeletonBones();
    for (std::size_t b = 0; b < bones.size() && b < prior.lengths.size(); ++b) {
      const auto [ja, jb] = bones[b];
      if (slot_[ja] >= 0 && slot_[jb] >= 0 && std::isfinite(prior.lengths[b]) && prior.lengths[b] > 0.0)
        terms_.push_back({Term::Bone, slot_[ja], slot_[jb], 0, Eigen::Vector2d::Zero(), 1.0, prior.lengths[b]});
    }
  }

  int size() const { return 3 * static_cast<int>(joints_.size()); }
  const std::vector<int>& joints() const { return joints_; }
  bool hasBones() const {
    for (const Term& t : terms_)
      if (t.kind == Term::Bone) return true;
    return false;
  }

  // Robust cost at x; with H and g, the Gauss-Newton system of the iteratively reweighted terms.
  double evaluate(const Eigen::VectorXd& x, Eigen::MatrixXd* H = nullptr, Eigen::VectorXd* g = nullptr) const {
    if (H) *H = Eigen::MatrixXd::Zero(size(), size());
    if (g) *g = Eigen::VectorXd::Zero(size());
    double cost = 0.0;
    for (const Term& t : terms_) {
      if (t.kind == Term::Observation) {
        const Eigen::Vector3d X = x.segment<3>(3 * t.a);
        const Camera& cam = rig_.cameras[t.view];
        const Eigen::Vector2d r = (projectPointUnchecked(cam, X) - t.pixel) * std::sqrt(t.weight) / prior_.pixelScale;
        if (!r.allFinite()) continue;
        const double norm = r.norm();
        const double w = norm <= kHuber ? 1.0 : kHuber / norm;  // Huber as reweighted least squares
        cost += norm <= kHuber ? 0.5 * norm * norm : kHuber * norm - 0.5 * kHuber * kHuber;
        if (!H) continue;
        Eigen::Matrix<double, 2, 3> J;
        for (int d = 0; d < 3; ++d) {
          Eigen::Vector3d step = Eigen::Vector3d::Zero();
          step[d] = 1e-6;
          J.col(d) = (projectPointUnchecked(cam, X + step) - projectPointUnchecked(cam, X - step)) / 2e-6;
        }
        J *= std::sqrt(t.weight) / prior_.pixelScale;
        if (!J.allFinite()) continue;
        H->block<3, 3>(3 * t.a, 3 * t.a) += w * J.transpose() * J;
        g->segment<3>(3 * t.a) += w * J.transpose() * r;
      } else {
        const Eigen::Vector3d d = x.segment<3>(3 * t.a) - x.segment<3>(3 * t.b);
        const double len = d.norm();
        if (!(len > 1e-9)) continue;
        const double r = (len - t.length) / prior_.toleranceMetres;
        cost += 0.5 * r * r;
        if (!H) continue;
        const Eigen::RowVector3d j = d.transpose() / (len * prior_.toleranceMetres);  // dr/dXa; dr/dXb = -j
        const Eigen::Matrix3d jj = j.transpose() * j;
        H->block<3, 3>(3 * t.a, 3 * t.a) += jj;
        H->block<3, 3>(3 * t.b, 3 * t.b) += jj;
        H->block<3, 3>(3 * t.a, 3 * t.b) -= jj;
        H->block<3, 3>(3 * t.b, 3 * t.a) -= jj;
        g->segment<3>(3 * t.a) += j.transpose() * r;
        g->segment<3>(3 * t.b) -= j.transpose() * r;
      }
    }
    return cost;
  }

private:
  const Rig& rig_;
  const BonePrior& prior_;
  PerJoint<int> slot_;
  std::vector<int> joints_;
  std::vector<Term> terms_;
};

}  // namespace

Skeleton3D fuseWithBonePrior(const Rig& rig, const FusedPose& pose, const BonePrior& prior) {
  const PriorProblem problem(rig, pose, prior);
  Skeleton3D out = pose.skeleton;
  if (problem.size() == 0 || !problem.hasBones()) return out;
  Eigen::VectorXd x(problem.size());
  for (std::size_t i = 0; i < problem.joints().size(); ++i) x.segment<3>(3 * i) = pose.skeleton.joints[problem.joints()[i]];

  double lambda = 1e-3;
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  double cost = problem.evaluate(x, &H, &g);
  for (int it = 0; it < kMaxIterations; ++it) {
    Eigen::MatrixXd damped = H;
    damped.diagonal() += lambda * H.diagonal().cwiseMax(1e-9);
    const Eigen::VectorXd step = damped.ldlt().solve(-g);
    if (!step.allFinite()) break;
    const Eigen::VectorXd next = x + step;
    const double nextCost = problem.evaluate(next);
    if (nextCost < cost) {
      x = next;
      const bool converged = step.lpNorm<Eigen::Infinity>() < 1e-7 || cost - nextCost < 1e-12 * cost;
      cost = problem.evaluate(x, &H, &g);
      lambda = std::max(lambda / 10.0, 1e-9);
      if (converged) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e8) break;
    }
  }
  for (std::size_t i = 0; i < problem.joints().size(); ++i) out.joints[problem.joints()[i]] = x.segment<3>(3 * i);
  return out;
}

}  // namespace mvreid
