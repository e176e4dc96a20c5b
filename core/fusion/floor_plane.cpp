#include "fusion/floor_plane.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

#include "util/error.hpp"

namespace mvreid {
namespace {

std::vector<Eigen::Vector3d> ankles(const std::vector<Skeleton3D>& people) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& s : people)
    for (Joint j : {Joint::RightAnkle, Joint::LeftAnkle}) {
      const int i = static_cast<int>(j);
      if (s.valid[i] && s.joints[i].allFinite()) out.push_back(s.joints[i]);
    }
  return out;
}

}  // namespace

Eigen::Vector3d worldAxisFromName(std::string_view name, const std::string& field) {
  const bool negative = !name.empty() && name.front() == '-';
  const std::string_view axis = negative ? name.substr(1) : name;
  const int i = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
  if (i < 0) throw Error("", "", field, "expected x, y, z, -x, -y or -z but got \"" + std::string(name) + "\"");
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  up[i] = negative ? -1.0 : 1.0;
  return up;
}

std::string worldAxisName(const Eigen::Vector3d& axis) {
  for (int i = 0; i < 3; ++i)
    for (const double sign : {1.0, -1.0}) {
      Eigen::Vector3d unit = Eigen::Vector3d::Zero();
      unit[i] = sign;
      if (axis == unit) return std::string(sign < 0 ? "-" : "") + "xyz"[i];
    }
  char text[96];
  std::snprintf(text, sizeof text, "(%g, %g, %g)", axis.x(), axis.y(), axis.z());
  return text;
}

std::optional<Eigen::Vector3d> estimateUpDirection(const std::vector<Skeleton3D>& people) {
  const int neck = static_cast<int>(Joint::Neck), ra = static_cast<int>(Joint::RightAnkle),
            la = static_cast<int>(Joint::LeftAnkle);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (const auto& s : people) {
    if (!s.valid[neck] || !(s.valid[ra] || s.valid[la])) continue;
    Eigen::Vector3d feet = Eigen::Vector3d::Zero();
    int n = 0;
    for (int a : {ra, la})
      if (s.valid[a]) {
        feet += s.joints[a];
        ++n;
      }
    const Eigen::Vector3d d = s.joints[neck] - feet / n;
    if (!d.allFinite() || d.norm() <= 0) continue;
    sum += d.normalized();
    ++count;
  }
  if (count == 0 || sum.norm() <= 0) return std::nullopt;
  return Eigen::Vector3d(sum.normalized());
}

std::optional<FloorPlane> estimateFloorPlane(const std::vector<Skeleton3D>& people, std::optional<Eigen::Vector3d> up,
                                             const FloorOptions& options) {
  if (!up) up = estimateUpDirection(people);
  if (!up || !up->allFinite() || up->norm() <= 0) return std::nullopt;
  const Eigen::Vector3d u = up->normalized();
  const std::vector<Eigen::Vector3d> pts = ankles(people);
  const double band = options.bandMetres;

  // The level band holding the most ankles (ties: the lower one, where the feet are).
  std::vector<double> h;
  for (const auto& p : pts) h.push_back(u.dot(p));
  std::sort(h.begin(), h.end());
  int best = 0;
  double level = 0.0;
  for (std::size_t i = 0, end = 0; i < h.size(); ++i) {
    while (end < h.size() && h[end] <= h[i] + 2 * band) ++end;
    const int count = static_cast<int>(end - i);
    if (count > best) {
      best = count;
      double sum = 0.0;
      for (std::size_t k = i; k < end; ++k) sum += h[k];
      level = sum / count;
    }
  }
  if (best < options.minSupport) return std::nullopt;

  FloorPlane floor;
  floor.normal = u;
  floor.offset = -level;
  std::vector<Eigen::Vector3d> near;
  for (const auto& p : pts)
    if (std::abs(floor.height(p)) <= band) near.push_back(p);
  floor.support = static_cast<int>(near.size());
  if (floor.support < std::max(3, options.minSupport)) return floor;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : near) mean += p;
  mean /= static_cast<double>(near.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : near) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  // Ankles along one line (a single person, or people in a row) leave the plane's tilt about
  // that line open: then the level plane stays.
  if (options.level || !(es.eigenvalues()(1) > 1e-6 * std::max(1e-12, es.eigenvalues()(2)))) {
    floor.offset = -u.dot(mean);
    return floor;
  }
  Eigen::Vector3d n = es.eigenvectors().col(0);
  if (n.dot(u) < 0) n = -n;
  floor.normal = n;
  floor.offset = -n.dot(mean);
  return floor;
}

double statureAbove(const FloorPlane& floor, const Skeleton3D& skeleton) {
  double top = -INFINITY, bottom = INFINITY;
  for (int j = 0; j < kJointCount; ++j)
    if (skeleton.valid[j]) {
      top = std::max(top, floor.height(skeleton.joints[j]));
      bottom = std::min(bottom, floor.height(skeleton.joints[j]));
    }
  return top >= bottom ? top - bottom : 0.0;
}

bool standsPlausibly(const FloorPlane& floor, const Skeleton3D& skeleton, const StanceLimits& limits) {
  const double stature = statureAbove(floor, skeleton);
  if (stature < limits.minStatureMetres || stature > limits.maxStatureMetres) return false;
  double foot = INFINITY;
  for (Joint j : {Joint::RightAnkle, Joint::LeftAnkle}) {
    const int i = static_cast<int>(j);
    if (skeleton.valid[i]) foot = std::min(foot, floor.height(skeleton.joints[i]));
  }
  return std::abs(foot) <= limits.maxFootHeightMetres;
}

}  // namespace mvreid
