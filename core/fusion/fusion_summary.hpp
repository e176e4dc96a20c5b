#pragma once
// What a fusion run tells about itself without ground truth: people per frame-set, their mean
// reprojection error, the floor under them, their statures above it and the people who do not
// stand on it plausibly (usually detections of different people, or of the background,
// associated by chance). The CLI's fuse summary and the studio's fusion panel both show it.

#include <optional>
#include <vector>

#include "fusion/floor_plane.hpp"
#include "fusion/fusion_result.hpp"
#include "util/json_file.hpp"

namespace mvreid {

struct FusedPersonId {
  int frameset = 0;
  int person = 0;
  auto operator<=>(const FusedPersonId&) const = default;
};

struct StatureRange {
  double min = 0.0, median = 0.0, max = 0.0;  // metres above the floor
};

struct FrameSetFusionSummary {
  int frameset = 0;
  int people = 0;
  int implausible = 0;                // people who do not stand on the floor plausibly
  double reprojectionErrorPx = 0.0;   // mean over the people's observed joints (views used)
  std::optional<double> medianStature;
};

struct FusionResultsSummary {
  int framesets = 0;
  int people = 0;
  double reprojectionErrorPx = 0.0;   // mean over the people of their mean reprojection error
  // The results' floor, or for a run that did not complete the floor under its people so far.
  std::optional<FloorPlane> floor;
  std::optional<StatureRange> stature;  // with a floor and people
  std::vector<FusedPersonId> implausible;
  std::vector<FrameSetFusionSummary> perFrameSet;  // in the results' order

  const FrameSetFusionSummary* find(int frameset) const;
};

FusionResultsSummary summarizeFusionResults(const FusionResults& results, const StanceLimits& limits = {});

// {"normal", "offset_m", "ankles", "stature_m": {"min", "median", "max"}, "implausible_people":
// [{"frameset", "person"}]}; null without a floor.
Json floorSummaryToJson(const FusionResultsSummary& summary);

}  // namespace mvreid
