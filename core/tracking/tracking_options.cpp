#include "tracking/tracking_options.hpp"

#include <cmath>
#include <sstream>

#include "util/error.hpp"

namespace mvreid {

std::string_view temporalFilterName(TemporalFilter filter) {
  switch (filter) {
    case TemporalFilter::None: return "none";
    case TemporalFilter::Butterworth: return "butterworth";
    case TemporalFilter::OneEuro: return "one-euro";
  }
  return "none";
}

TemporalFilter temporalFilterFromName(std::string_view name, const std::string& field) {
  if (name == "none") return TemporalFilter::None;
  if (name == "butterworth") return TemporalFilter::Butterworth;
  if (name == "one-euro") return TemporalFilter::OneEuro;
  throw Error("", "", field, "expected butterworth, one-euro or none but got \"" + std::string(name) + "\"");
}

void checkTrackingOptions(const TrackingOptions& o) {
  const auto finiteAtLeast = [](double v, double min) { return std::isfinite(v) && v >= min; };
  if (!finiteAtLeast(o.gateMetres, 0.0)) throw Error("", "", "gate_m", "expected a finite distance of 0 m or more");
  if (!finiteAtLeast(o.maxSpeed, 0.0)) throw Error("", "", "max_speed_mps", "expected a finite speed of 0 m/s or more");
  if (o.maxGap < 0) throw Error("", "", "max_gap", "expected 0 or more frame-sets");
  if (!(o.cutoffHz > 0.0) || !std::isfinite(o.cutoffHz))
    throw Error("", "", "cutoff_hz", "expected a positive, finite cut-off in Hz");
  if (o.order < 1 || o.order > 10) throw Error("", "", "order", "expected a filter order from 1 to 10");
  checkOneEuroOptions(o.oneEuro);
  if (!(o.boneToleranceMetres > 0.0) || !std::isfinite(o.boneToleranceMetres))
    throw Error("", "", "bone_tolerance_m", "expected a positive, finite tolerance in metres");
  if (!o.enabled && o.filter != TemporalFilter::None)
    throw Error("", "", "filter", "filters the tracks of people: it needs tracking");
  if (!o.enabled && o.bonePrior) throw Error("", "", "bone_prior", "uses each track's bone lengths: it needs tracking");
  if (!(o.facingWindowSeconds > 0.0) || !std::isfinite(o.facingWindowSeconds))
    throw Error("", "", "facing_window_s", "expected a positive, finite time in seconds");
  if (!o.enabled && o.consistentFacing)
    throw Error("", "", "consistent_facing", "keeps each track's facing: it needs tracking");
}

void checkTrackingRate(const TrackingOptions& o, double rateHz) {
  if (!o.enabled || o.filter != TemporalFilter::Butterworth || o.cutoffHz < rateHz / 2.0) return;
  const auto hertz = [](double v) {
    std::ostringstream s;
    s.precision(3);
    s << v << " Hz";
    return s.str();
  };
  throw Error("", "", "cutoff_hz",
              "the cut-off " + hertz(o.cutoffHz) + " is not below half the frame-set rate (" + hertz(rateHz) +
                  " / 2): choose a lower cut-off or keep more frame-sets");
}

Json trackingOptionsToJson(const TrackingOptions& o) {
  if (!o.enabled) return nullptr;
  Json j = {{"gate_m", o.gateMetres},
            {"max_speed_mps", o.maxSpeed},
            {"max_gap", o.maxGap},
            {"filter", temporalFilterName(o.filter)},
            {"bone_prior", o.bonePrior},
            {"consistent_facing", o.consistentFacing}};
  if (o.filter == TemporalFilter::Butterworth) {
    j["cutoff_hz"] = o.cutoffHz;
    j["order"] = o.order;
  }
  if (o.filter == TemporalFilter::OneEuro) {
    j["min_cutoff_hz"] = o.oneEuro.minCutoffHz;
    j["beta"] = o.oneEuro.beta;
    j["derivative_cutoff_hz"] = o.oneEuro.derivativeCutoffHz;
  }
  if (o.bonePrior) j["bone_tolerance_m"] = o.boneToleranceMetres;
  if (o.consistentFacing) j["facing_window_s"] = o.facingWindowSeconds;
  return j;
}

}  // namespace mvreid
