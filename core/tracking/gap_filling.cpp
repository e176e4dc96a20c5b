#include "tracking/gap_filling.hpp"

namespace mvreid {

std::vector<bool> fillGaps(std::vector<std::optional<Eigen::Vector3d>>& x, int maxGap) {
  const int n = static_cast<int>(x.size());
  std::vector<bool> filled(n, false), known(n);
  for (int i = 0; i < n; ++i) known[i] = x[i].has_value();
  int a = -1;  // the last known sample
  for (int b = 0; b < n; ++b) {
    if (!known[b]) continue;
    const int gap = b - a - 1;
    if (a >= 0 && gap > 0 && gap <= maxGap) {
      const Eigen::Vector3d p0 = *x[a], p1 = *x[b];
      const Eigen::Vector3d chord = (p1 - p0) / (b - a);  // per sample
      const Eigen::Vector3d m0 = a > 0 && known[a - 1] ? Eigen::Vector3d(p0 - *x[a - 1]) : chord;
      const Eigen::Vector3d m1 = b + 1 < n && known[b + 1] ? Eigen::Vector3d(*x[b + 1] - p1) : chord;
      const double h = b - a;
      for (int i = a + 1; i < b; ++i) {
        const double t = (i - a) / h, t2 = t * t, t3 = t2 * t;
        x[i] = (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * h * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * h * m1;
        filled[i] = true;
      }
    }
    a = b;
  }
  return filled;
}

}  // namespace mvreid
