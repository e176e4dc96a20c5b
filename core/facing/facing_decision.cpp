#include "facing/facing_decision.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace mvreid {

std::optional<Eigen::Vector3d> facingDirection(const Skeleton3D& s, const Eigen::Vector3d& up) {
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
  for (const auto& [r, l] : {std::pair{Joint::RightHip, Joint::LeftHip}, std::pair{Joint::RightShoulder, Joint::LeftShoulder}}) {
    const int a = static_cast<int>(r), b = static_cast<int>(l);
    if (!s.valid[a] || !s.valid[b]) return std::nullopt;
    right += s.joints[a] - s.joints[b];
  }
  const Eigen::Vector3d u = up.normalized();
  const Eigen::Vector3d f = u.cross(right);
  // A side (nearly) along up has no horizontal facing.
  if (!(f.norm() > 1e-3 * right.norm())) return std::nullopt;
  return f.normalized();
}

std::optional<Eigen::Vector3d> horizontalDirection(const Eigen::Vector3d& v, const Eigen::Vector3d& up) {
  const Eigen::Vector3d u = up.normalized();
  const Eigen::Vector3d h = v - v.dot(u) * u;
  if (!(h.norm() > 1e-6 * v.norm()) || !(v.norm() > 0)) return std::nullopt;
  return h.normalized();
}

std::optional<Eigen::Vector3d> bodyUpDirection(const Skeleton3D& s) {
  const int neck = static_cast<int>(Joint::Neck), rh = static_cast<int>(Joint::RightHip), lh = static_cast<int>(Joint::LeftHip);
  if (!s.valid[neck] || !s.valid[rh] || !s.valid[lh]) return std::nullopt;
  const Eigen::Vector3d axis = s.joints[neck] - 0.5 * (s.joints[rh] + s.joints[lh]);
  if (!(axis.norm() > 0)) return std::nullopt;
  return axis.normalized();
}

double facingSupport(const Eigen::Vector3d& facing, const std::vector<FacingEvidence>& evidence) {
  double support = 0.0;
  for (const FacingEvidence& e : evidence) {
    const double c = facing.dot(e.direction);
    const double clear = std::max(0.0, std::abs(c) - kFacingAmbiguity) / (1.0 - kFacingAmbiguity);
    support += e.weight * std::copysign(clear, c);
  }
  return support;
}

std::optional<PersonFacing> decideFacing(const Skeleton3D& skeleton, const Eigen::Vector3d& up,
                                         std::vector<FacingEvidence> evidence) {
  const std::optional<Eigen::Vector3d> f = facingDirection(skeleton, up);
  if (!f) return std::nullopt;
  const double support = facingSupport(*f, evidence);
  PersonFacing out;
  out.swapped = support < 0;
  out.direction = out.swapped ? Eigen::Vector3d(-*f) : *f;
  out.confidence = 1.0 / (1.0 + std::exp(-std::abs(support)));
  out.evidence = std::move(evidence);
  return out;
}

}  // namespace mvreid
