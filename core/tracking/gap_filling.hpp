#pragma once
// Filling the gaps of a sampled trajectory: a run of at most maxGap missing samples between two
// known ones is filled by cubic Hermite interpolation, its end slopes from the known samples
// around the gap (the neighbour beyond each end, or the chord where there is none), so a
// straight or evenly curving motion is continued smoothly and a single known sample on a side
// gives a straight line. Gaps at the ends, or longer than maxGap, stay empty.

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace mvreid {

// Fills `samples` in place; returns per sample whether it was filled.
std::vector<bool> fillGaps(std::vector<std::optional<Eigen::Vector3d>>& samples, int maxGap);

}  // namespace mvreid
