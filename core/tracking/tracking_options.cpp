#include "tracking/tracking_options.hpp"

#include <cmath>
#include <sstream>

#include "util/error.hpp"

namespace mvreid {

std::string_view temporalFilterName(TemporalFilter filter) {
  switch (filter) {
    case TemporalFilter::None:
      return "none";
    case TemporalFilter::Butterworth:
      return "butterworth";
    case TemporalFilter::OneEuro:
      return "one-euro";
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

namespace {

// A tracking option: applies with tracking, recorded under "tracking".
OptionInfo trackingOption(std::string name, OptionKind kind, std::string label, std::string help) {
  return option(std::move(name), kind, MVREID_OPTION_TEXT("options", "Tracking"), std::move(label), std::move(help))
      .appliesWith("track", {"true"})
      .recordedIn("tracking");
}

OptionSet<TrackingOptions> declareTracking() {
  OptionSet<TrackingOptions> s;
  s.add(
      option("track", OptionKind::Flag, MVREID_OPTION_TEXT("options", "Tracking"),
             MVREID_OPTION_TEXT("options", "Follow people over frame-sets"),
             MVREID_OPTION_TEXT("options",
                                "Follow people over the frame-sets: a track id per person, gaps filled, "
                                "filters and priors per track"))
          .describedAs("tracked"),
      [](auto& t) -> auto& { return t.enabled; });
  s.add(
      trackingOption("gate_m", OptionKind::Number, MVREID_OPTION_TEXT("options", "Gate"),
                     MVREID_OPTION_TEXT("options",
                                        "Metres a person may be from where the track is expected (plus "
                                        "the fastest motion per second unseen)"))
          .withUnit("m")
          .inRange(0, std::nullopt)
          .onCommandLine("gate"),
      [](auto& t) -> auto& { return t.gateMetres; });
  s.add(
      trackingOption("max_speed_mps", OptionKind::Number, MVREID_OPTION_TEXT("options", "Fastest motion"),
                     MVREID_OPTION_TEXT("options", "Fastest motion of a person"))
          .withUnit("m/s")
          .inRange(0, std::nullopt)
          .onCommandLine("max-speed"),
      [](auto& t) -> auto& { return t.maxSpeed; });
  s.add(
      trackingOption("max_gap", OptionKind::Integer, MVREID_OPTION_TEXT("options", "Longest gap"),
                     MVREID_OPTION_TEXT("options",
                                        "Frame-sets a track may miss; joints and people missing this "
                                        "long are filled in"))
          .inRange(0, 1000000),
      [](auto& t) -> auto& { return t.maxGap; });
  s.addChoice(
      trackingOption("filter", OptionKind::Choice, MVREID_OPTION_TEXT("options", "Smoothing"),
                     MVREID_OPTION_TEXT("options",
                                        "butterworth: zero-lag, forward-backward; one-euro: "
                                        "causal, for live use; none"))
          .withChoices({{"none", MVREID_OPTION_TEXT("options", "None")},
                        {"butterworth", MVREID_OPTION_TEXT("options", "Butterworth (zero lag)")},
                        {"one-euro", MVREID_OPTION_TEXT("options", "One-euro (causal)")}})
          .savedAs("track_filter")
          .describedAs("%1"),
      [](auto& t) -> auto& { return t.filter; }, temporalFilterName,
      [](const std::string& text, const std::string& field) { return temporalFilterFromName(text, field); });
  s.add(
      trackingOption("cutoff_hz", OptionKind::Number, MVREID_OPTION_TEXT("options", "Cut-off"),
                     MVREID_OPTION_TEXT("options", "Butterworth cut-off, below half the frame-set rate"))
          .withUnit("Hz")
          .inRange(0.001, std::nullopt)
          .appliesWith("filter", {"butterworth"})
          .onCommandLine("cutoff"),
      [](auto& t) -> auto& { return t.cutoffHz; });
  s.add(
      trackingOption("order", OptionKind::Integer, MVREID_OPTION_TEXT("options", "Order"),
                     MVREID_OPTION_TEXT("options", "Butterworth order of each pass"))
          .inRange(1, 10)
          .appliesWith("filter", {"butterworth"}),
      [](auto& t) -> auto& { return t.order; });
  s.add(
      trackingOption("min_cutoff_hz", OptionKind::Number, MVREID_OPTION_TEXT("options", "Still cut-off"),
                     MVREID_OPTION_TEXT("options", "One-euro cut-off of a still joint"))
          .withUnit("Hz")
          .inRange(0.001, std::nullopt)
          .appliesWith("filter", {"one-euro"})
          .onCommandLine("min-cutoff"),
      [](auto& t) -> auto& { return t.oneEuro.minCutoffHz; });
  s.add(
      trackingOption("beta", OptionKind::Number, MVREID_OPTION_TEXT("options", "Speed coefficient"),
                     MVREID_OPTION_TEXT("options", "One-euro cut-off added per m/s of speed"))
          .inRange(0, std::nullopt)
          .appliesWith("filter", {"one-euro"}),
      [](auto& t) -> auto& { return t.oneEuro.beta; });
  s.add(
      trackingOption("derivative_cutoff_hz", OptionKind::Number, MVREID_OPTION_TEXT("options", "Speed cut-off"),
                     MVREID_OPTION_TEXT("options", "One-euro cut-off of its speed estimate"))
          .withUnit("Hz")
          .inRange(0.001, std::nullopt)
          .appliesWith("filter", {"one-euro"})
          .onCommandLine("derivative-cutoff"),
      [](auto& t) -> auto& { return t.oneEuro.derivativeCutoffHz; });
  s.add(
      trackingOption("bone_prior", OptionKind::Flag, MVREID_OPTION_TEXT("options", "Bone-length prior"),
                     MVREID_OPTION_TEXT("options",
                                        "Fuse each frame-set again with the track's median bone lengths "
                                        "as a soft prior"))
          .describedAs("bone prior"),
      [](auto& t) -> auto& { return t.bonePrior; });
  s.add(
      trackingOption("bone_tolerance_m", OptionKind::Number, MVREID_OPTION_TEXT("options", "Bone tolerance"),
                     MVREID_OPTION_TEXT("options",
                                        "Metres off its length at which a bone costs as much as a "
                                        "typical observation's error"))
          .withUnit("m")
          .inRange(0.0001, std::nullopt)
          .appliesWith("bone_prior", {"true"})
          .onCommandLine("bone-tolerance"),
      [](auto& t) -> auto& { return t.boneToleranceMetres; });
  s.add(
      trackingOption("consistent_facing", OptionKind::Flag, MVREID_OPTION_TEXT("options", "Consistent facing"),
                     MVREID_OPTION_TEXT("options",
                                        "Exchange left and right where that keeps the person facing the "
                                        "way they face in the frame-sets around (flip-aware fusion "
                                        "cannot tell; wrong for people who turn quickly)"))
          .describedAs("consistent facing"),
      [](auto& t) -> auto& { return t.consistentFacing; });
  s.add(
      trackingOption("facing_window_s", OptionKind::Number, MVREID_OPTION_TEXT("options", "Facing window"),
                     MVREID_OPTION_TEXT("options", "Seconds around a frame-set whose facings it must agree with"))
          .withUnit("s")
          .inRange(0.001, std::nullopt)
          .appliesWith("consistent_facing", {"true"})
          .onCommandLine("facing-window"),
      [](auto& t) -> auto& { return t.facingWindowSeconds; });
  return s;
}

}  // namespace

const OptionSet<TrackingOptions>& trackingOptionSet() {
  static const OptionSet<TrackingOptions> set = declareTracking();
  return set;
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
  Json j = {{"gate_m", o.gateMetres},    {"max_speed_mps", o.maxSpeed},
            {"max_gap", o.maxGap},       {"filter", temporalFilterName(o.filter)},
            {"bone_prior", o.bonePrior}, {"consistent_facing", o.consistentFacing}};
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
