#include "tracking/facing_continuity.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "util/error.hpp"

namespace mvreid {

std::vector<bool> facingFlips(const std::vector<std::optional<Eigen::Vector3d>>& facing, const std::vector<double>& times,
                              double windowSeconds, const std::vector<double>& support) {
  if (facing.size() != times.size()) throw Error("", "", "times", "expected one time per facing");
  if (!support.empty() && support.size() != facing.size()) throw Error("", "", "support", "expected one support per facing");
  const std::size_t n = facing.size();
  // Neighbours: the frames with a facing within the window. Only a clear verdict counts:
  // facings within 60 degrees agree, more than 120 degrees apart disagree, in between (a fast
  // turn between sparse frame-sets) say nothing.
  std::vector<std::vector<std::size_t>> neighbours(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && facing[i] && facing[j] && std::abs(times[j] - times[i]) <= windowSeconds) neighbours[i].push_back(j);
  auto evidence = [&](std::size_t i, std::size_t j) {
    const double c = facing[i]->dot(*facing[j]);
    return std::abs(c) >= 0.5 ? c : 0.0;
  };
  std::vector<int> sign(n, 1);
  // Each flip raises the sum over neighbour pairs of sign_i sign_j evidence_ij by a positive
  // amount; the sum is bounded, so this ends. The bound on passes is a guard only.
  for (std::size_t pass = 0; pass < 2 * n + 2; ++pass) {
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      double agreement = support.empty() || !facing[i] ? 0.0 : support[i];
      for (std::size_t j : neighbours[i]) agreement += sign[j] * evidence(i, j);
      if (sign[i] * agreement < 0) {
        sign[i] = -sign[i];
        changed = true;
      }
    }
    if (!changed) break;
  }
  std::vector<bool> flips(n);
  for (std::size_t i = 0; i < n; ++i) flips[i] = sign[i] < 0;
  return flips;
}

}  // namespace mvreid
