#pragma once
// The median of a list of numbers, one definition for every module.

#include <algorithm>
#include <limits>
#include <vector>

namespace mvreid {

// The middle value, or the mean of the two middle values of an even count; NaN for no values.
inline double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  if (values.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(values.begin(), mid));
}

}  // namespace mvreid
