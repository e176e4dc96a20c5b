#include "skeleton/skeleton_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace mvreid {
namespace {

double meanOrInfinity(double sum, int count) {
  return count > 0 ? sum / count : std::numeric_limits<double>::infinity();
}

// `estimate(j)` and `truth(j)`: the joint's position or nullopt.
template <typename Estimate, typename Truth>
SkeletonDistance distanceOf(const Estimate& estimate, const Truth& truth) {
  SkeletonDistance d;
  // Distance from the estimate's joint a to the truth's joint b, when both are there.
  const auto between = [&](int a, int b) -> std::optional<double> {
    const auto e = estimate(a);
    const auto t = truth(b);
    if (!e || !t) return std::nullopt;
    return (*e - *t).norm();
  };
  for (int j = 0; j < kJointCount; ++j) {
    if (const auto same = between(j, j)) {
      d.asIsSum += *same;
      ++d.asIsJoints;
    }
    if (const auto cross = between(j, mirroredJoint(j))) {
      d.mirroredSum += *cross;
      ++d.mirroredJoints;
    }
    const int other = mirroredJoint(j);
    if (other == j) {  // head, neck
      if (const auto same = between(j, j)) {
        d.sideFreeSum += *same;
        ++d.sideFreeJoints;
      }
      continue;
    }
    if (other < j) continue;  // the pair was taken at its first joint
    // The pair in each pairing: the mean over the distances it has; the nearer one counts.
    double sums[2] = {0, 0};
    int counts[2] = {0, 0};
    for (const auto& [a, b, pairing] : {std::tuple{j, j, 0}, std::tuple{other, other, 0}, std::tuple{j, other, 1},
                                        std::tuple{other, j, 1}})
      if (const auto dist = between(a, b)) {
        sums[pairing] += *dist;
        ++counts[pairing];
      }
    const double mean[2] = {meanOrInfinity(sums[0], counts[0]), meanOrInfinity(sums[1], counts[1])};
    const int nearer = mean[1] < mean[0] ? 1 : 0;
    if (counts[nearer] == 0) continue;
    d.sideFreeSum += sums[nearer];
    d.sideFreeJoints += counts[nearer];
  }
  return d;
}

}  // namespace

void SkeletonDistance::add(const SkeletonDistance& o) {
  asIsSum += o.asIsSum;
  asIsJoints += o.asIsJoints;
  mirroredSum += o.mirroredSum;
  mirroredJoints += o.mirroredJoints;
  sideFreeSum += o.sideFreeSum;
  sideFreeJoints += o.sideFreeJoints;
}

double SkeletonDistance::asIs() const { return meanOrInfinity(asIsSum, asIsJoints); }
double SkeletonDistance::mirrored() const { return meanOrInfinity(mirroredSum, mirroredJoints); }
double SkeletonDistance::sideFree() const { return meanOrInfinity(sideFreeSum, sideFreeJoints); }

SkeletonDistance compareSkeletons(const Skeleton2D& estimate, const Skeleton2D& truth) {
  const auto at = [](const Skeleton2D& s) {
    return [&s](int j) { return s.valid[j] ? std::optional<Eigen::Vector2d>(s.joints[j]) : std::nullopt; };
  };
  return distanceOf(at(estimate), at(truth));
}

SkeletonDistance compareSkeletons(const Skeleton3D& estimate, const Skeleton3D& truth) {
  const auto at = [](const Skeleton3D& s) {
    return [&s](int j) { return s.valid[j] ? std::optional<Eigen::Vector3d>(s.joints[j]) : std::nullopt; };
  };
  return distanceOf(at(estimate), at(truth));
}

SkeletonDistance compareSkeletons(const Skeleton3D& estimate, const PerJoint<std::optional<Eigen::Vector3d>>& truth) {
  return distanceOf(
      [&](int j) { return estimate.valid[j] ? std::optional<Eigen::Vector3d>(estimate.joints[j]) : std::nullopt; },
      [&](int j) { return truth[j]; });
}

}  // namespace mvreid
