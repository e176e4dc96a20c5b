#include "fusion/fusion_summary.hpp"

#include <algorithm>

namespace mvreid {
namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace

const FrameSetFusionSummary* FusionResultsSummary::find(int frameset) const {
  for (const auto& f : perFrameSet)
    if (f.frameset == frameset) return &f;
  return nullptr;
}

FusionResultsSummary summarizeFusionResults(const FusionResults& results, const StanceLimits& limits) {
  FusionResultsSummary s;
  s.floor = results.floor ? results.floor : estimateFloorPlane(results.skeletons());
  s.framesets = static_cast<int>(results.framesets.size());
  std::vector<double> statures;
  double errorSum = 0.0;
  for (const auto& f : results.framesets) {
    FrameSetFusionSummary fs;
    fs.frameset = f.frameset;
    fs.people = static_cast<int>(f.people.size());
    std::vector<double> here;
    double frameSetError = 0.0;
    for (const auto& p : f.people) {
      const double e = p.pose.meanErrorPx();
      frameSetError += e;
      errorSum += e;
      if (!s.floor) continue;
      here.push_back(statureAbove(*s.floor, p.pose.skeleton));
      if (!standsPlausibly(*s.floor, p.pose.skeleton, limits)) {
        s.implausible.push_back({f.frameset, p.person});
        ++fs.implausible;
      }
    }
    if (fs.people > 0) fs.reprojectionErrorPx = frameSetError / fs.people;
    if (!here.empty()) fs.medianStature = median(here);
    statures.insert(statures.end(), here.begin(), here.end());
    s.people += fs.people;
    s.perFrameSet.push_back(fs);
  }
  if (s.people > 0) s.reprojectionErrorPx = errorSum / s.people;
  if (!statures.empty())
    s.stature = StatureRange{*std::min_element(statures.begin(), statures.end()), median(statures),
                             *std::max_element(statures.begin(), statures.end())};
  return s;
}

Json floorSummaryToJson(const FusionResultsSummary& summary) {
  if (!summary.floor) return nullptr;
  const FloorPlane& floor = *summary.floor;
  Json implausible = Json::array();
  for (const auto& id : summary.implausible) implausible.push_back({{"frameset", id.frameset}, {"person", id.person}});
  Json out = {{"normal", {floor.normal.x(), floor.normal.y(), floor.normal.z()}},
              {"offset_m", floor.offset},
              {"ankles", floor.support},
              {"implausible_people", std::move(implausible)}};
  if (summary.stature)
    out["stature_m"] = {{"min", summary.stature->min}, {"median", summary.stature->median}, {"max", summary.stature->max}};
  return out;
}

}  // namespace mvreid
