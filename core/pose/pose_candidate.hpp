#pragma once
// A 2D pose candidate in one view: what a detector (real or simulated) proposes and
// what fusion consumes. Coordinates are pixels of the original image, 0-based.

#include <string>
#include <vector>

#include "skeleton/skeleton.hpp"

namespace mvreid {

// One part box of the parts-based detector (corners inclusive, as the original draws them).
struct PartBox {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  int mixture = 0;  // 0-based
};

struct PoseCandidate {
  Skeleton2D skeleton;          // 14 joints in project order
  double score = 0.0;           // detector confidence (higher is better)
  std::vector<PartBox> parts;   // the detector's part boxes, empty for simulated candidates
  int component = 0;            // detector component, 0-based
};

// The candidates of one view, best score first.
using ViewCandidates = std::vector<PoseCandidate>;

}  // namespace mvreid
