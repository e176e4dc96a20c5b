#pragma once
// The original detector's reference outputs (../shared/pbd-reference): rows of 132 numbers per
// candidate (26 part boxes x1 y1 x2 y2 mixture, 1-based, then component and score).

#include <filesystem>
#include <string>
#include <vector>

#include "pose/parts_detector.hpp"

namespace mvreid::test {

using ReferenceRow = std::vector<double>;

// Rows of a reference CSV, decompressed through gzip when the name ends in .gz.
std::vector<ReferenceRow> readReferenceCsv(const std::filesystem::path& path);

// A reference row (1-based, mixtures 1-based) against a port detection: boxes within 0.01 px,
// the same mixtures and component, the score within 1e-3. `why` says what differs.
bool sameAsReference(const PartsDetection& detection, const ReferenceRow& row, std::string* why = nullptr);

}  // namespace mvreid::test
