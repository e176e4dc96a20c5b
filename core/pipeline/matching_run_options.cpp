#include "pipeline/matching_run_options.hpp"

#include <algorithm>
#include <filesystem>

#include "reid/skeleton_signature.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

std::vector<OptionChoice> namedChoices(const std::vector<std::string>& names) {
  std::vector<OptionChoice> out;
  for (const std::string& n : names) out.push_back({n, n});
  return out;
}

// What is matched: the descriptors, distance, strategy, gallery and joint weights. The panel has
// its own editors for these (a list of descriptors to tick, the gallery's frame-set picker, the
// joint groups' weights from the detection rates), so they are the command line's only.
void declareMatching(OptionSet<MatchingRunOptions>& s) {
  const std::string g = MVREID_OPTION_TEXT("options", "Matching");
  std::vector<std::string> descriptors, distances;
  for (DescriptorKind k : allDescriptors()) descriptors.emplace_back(descriptorName(k));
  for (DistanceKind d : allDistances()) distances.emplace_back(distanceName(d));
  s.add(
      option("gallery", OptionKind::Text, g, MVREID_OPTION_TEXT("options", "Gallery"),
             MVREID_OPTION_TEXT("options",
                                "Gallery models: frame-sets for everybody (0-2,7), per person (p1=0,4;p2=3), or "
                                "leave-one-out (each frame-set in turn the queries, the others the gallery)"))
          .onCommandLine("gallery", 'g')
          .commandLineOnly(),
      [](auto& o) -> auto& { return o.gallery; });
  s.add(
      option("descriptor", OptionKind::Choice, g, MVREID_OPTION_TEXT("options", "Descriptor"),
             MVREID_OPTION_TEXT("options", "The descriptor taken at each joint"))
          .withChoices(namedChoices(descriptors))
          .commandLineOnly(),
      [](const MatchingRunOptions& o) -> OptionValue {
        return o.descriptors.empty() ? OptionValue{} : OptionValue(std::string(descriptorName(o.descriptors.front())));
      },
      [](MatchingRunOptions& o, const OptionValue& v) {
        const auto* text = std::get_if<std::string>(&v);
        const auto kind = text ? parseDescriptor(*text) : std::nullopt;
        if (!kind) throw Error("", "", "descriptor", "unknown descriptor");
        o.descriptors = {*kind};
      });
  s.add(
      option("distance", OptionKind::Choice, g, MVREID_OPTION_TEXT("options", "Distance"),
             MVREID_OPTION_TEXT("options",
                                "Between two descriptors: correlation, chi-square, intersection or bhattacharyya for "
                                "histograms, euclidean for SIFT and SURF"))
          .withChoices(namedChoices(distances))
          .unsetMeans(MVREID_OPTION_TEXT("options", "each descriptor's default (correlation, euclidean)"))
          .commandLineOnly(),
      [](const MatchingRunOptions& o) -> OptionValue {
        return o.distance ? OptionValue(std::string(distanceName(*o.distance))) : OptionValue{};
      },
      [](MatchingRunOptions& o, const OptionValue& v) {
        if (std::holds_alternative<std::monostate>(v)) return o.distance.reset();
        const auto* text = std::get_if<std::string>(&v);
        const auto d = text ? parseDistance(*text) : std::nullopt;
        if (!d) throw Error("", "", "distance", "unknown distance");
        o.distance = *d;
      });
  s.addChoice(
      option("strategy", OptionKind::Choice, g, MVREID_OPTION_TEXT("options", "Strategy"),
             MVREID_OPTION_TEXT("options", "Skeleton parts matching (spm), full skeleton matching (fsm), or fsm "
                                           "between views of the same camera (§3.3)"))
          .withChoices({{"spm", MVREID_OPTION_TEXT("options", "Skeleton parts matching (SPM)")},
                        {"fsm", MVREID_OPTION_TEXT("options", "Full skeleton matching (FSM)")},
                        {"fsm-same-camera", MVREID_OPTION_TEXT("options", "FSM, same camera")}})
          .commandLineOnly(),
      [](auto& o) -> auto& { return o.strategy; }, strategyName,
      [](const std::string& t, const std::string& option) {
        const auto strategy = parseStrategy(t);
        if (!strategy) throw Error("", "", option, "expected spm, fsm or fsm-same-camera");
        return *strategy;
      });
  s.add(
      option("all_methods", OptionKind::Flag, g, MVREID_OPTION_TEXT("options", "Every method"),
             MVREID_OPTION_TEXT("options", "Evaluate every descriptor, distance and strategy (Table 4.2)"))
          .commandLineOnly(),
      [](auto& o) -> auto& { return o.allMethods; });
  s.add(
      option("theta", OptionKind::Text, g, MVREID_OPTION_TEXT("options", "Joint weights"),
             MVREID_OPTION_TEXT("options", "Joint weights: 14 values, 7 per joint group, or default (Table 4.1)"))
          .commandLineOnly(),
      [](auto& o) -> auto& { return o.theta; });
  s.add(
      option("threads", OptionKind::Integer, g, MVREID_OPTION_TEXT("options", "Threads"),
             MVREID_OPTION_TEXT("options", "Matching threads"))
          .inRange(1, 64)
          .commandLineOnly(),
      [](auto& o) -> auto& { return o.threads; });
}

// Where and how the descriptors are taken: the panel's sampling form.
void declareSampling(OptionSet<MatchingRunOptions>& s) {
  const std::string g = MVREID_OPTION_TEXT("options", "Sampling");
  s.add(
      option("bins", OptionKind::Integer, g, MVREID_OPTION_TEXT("options", "Histogram bins"),
             MVREID_OPTION_TEXT("options", "Histogram bins per dimension (8 for RGB and HSV, 16 for rg by default)"))
          .inRange(0, 64)
          .minimumMeans(MVREID_OPTION_TEXT("options", "the descriptor's default")),
      [](auto& o) -> auto& { return o.bins; });
  s.add(
      option("patch_fraction", OptionKind::Number, g, MVREID_OPTION_TEXT("options", "Square side"),
             MVREID_OPTION_TEXT("options", "Square patches: side as a fraction of the skeleton height"))
          .inRange(0.01, 1.0),
      [](auto& o) -> auto& { return o.patchFraction; });
  s.addChoice(
      option("patches", OptionKind::Choice, g, MVREID_OPTION_TEXT("options", "Patches"),
             MVREID_OPTION_TEXT("options",
                                "With fused results: body (each joint's part of the projected 3D body, on the "
                                "person's pixels) or squares (a square at each reprojected joint, the method's §3.1)"))
          .withChoices({{"body", MVREID_OPTION_TEXT("options", "Parts of the body")},
                        {"squares", MVREID_OPTION_TEXT("options", "Squares at the joints")}}),
      [](auto& o) -> auto& { return o.sampling.placement; }, patchPlacementName,
      [](const std::string& t, const std::string& option) {
        const auto placement = parsePatchPlacement(t);
        if (!placement) throw Error("", "", option, "expected body or squares but got \"" + t + "\"");
        return *placement;
      });
  s.add(
      option("mask_squares", OptionKind::Flag, g, MVREID_OPTION_TEXT("options", "Mask the squares"),
             MVREID_OPTION_TEXT("options", "With square patches: keep only the person's pixels of each square")),
      [](auto& o) -> auto& { return o.sampling.maskSquares; });
  s.add(
      option("background", OptionKind::Text, g, MVREID_OPTION_TEXT("options", "Background"),
             MVREID_OPTION_TEXT("options",
                                "Empty scene per camera for the person masks: median (of the recording's frame-sets), "
                                "none, or a folder of <camera>.png|jpg")),
      [](const MatchingRunOptions& o) -> OptionValue {
        switch (o.sampling.background) {
          case BackgroundSource::Median: return std::string("median");
          case BackgroundSource::None: return std::string("none");
          case BackgroundSource::Folder: break;
        }
        return o.sampling.backgroundFolder.string();
      },
      [](MatchingRunOptions& o, const OptionValue& v) {
        const auto* text = std::get_if<std::string>(&v);
        if (!text) throw Error("", "", "background", "expected median, none or a folder");
        o.sampling.backgroundFolder.clear();
        if (*text == "median") {
          o.sampling.background = BackgroundSource::Median;
        } else if (*text == "none") {
          o.sampling.background = BackgroundSource::None;
        } else {
          if (!std::filesystem::is_directory(*text))
            throw Error(*text, "", "background", "expected median, none or a folder of empty-scene images (<camera>.png)");
          o.sampling.background = BackgroundSource::Folder;
          o.sampling.backgroundFolder = *text;
        }
      });
  s.add(
      option("background_frames", OptionKind::Integer, g, MVREID_OPTION_TEXT("options", "Background frame-sets"),
             MVREID_OPTION_TEXT("options", "Frame-sets the median background uses at most")),
      [](auto& o) -> auto& { return o.sampling.backgroundFrames; });
  s.add(
      option("foreground_threshold", OptionKind::Number, g, MVREID_OPTION_TEXT("options", "Foreground threshold"),
             MVREID_OPTION_TEXT("options", "Summed BGR difference from the background above which a pixel is a person's")),
      [](auto& o) -> auto& { return o.sampling.foreground.threshold; });
  s.add(
      option("body_scale", OptionKind::Number, g, MVREID_OPTION_TEXT("options", "Body scale"),
             MVREID_OPTION_TEXT("options", "Scale of the body shape around the 3D skeleton")),
      [](auto& o) -> auto& { return o.sampling.body.scale; });
  s.add(
      option("min_joint_pixels", OptionKind::Integer, g, MVREID_OPTION_TEXT("options", "Minimum joint pixels"),
             MVREID_OPTION_TEXT("options", "A joint with fewer visible pixels of its part of the body is not described")),
      [](auto& o) -> auto& { return o.sampling.minJointPixels; });
  s.add(
      option("keep_occluded", OptionKind::Flag, g, MVREID_OPTION_TEXT("options", "Keep occluded joints"),
             MVREID_OPTION_TEXT("options", "Describe joints hidden by another person too")),
      [](const MatchingRunOptions& o) -> OptionValue { return !o.sampling.leaveOutOccluded; },
      [](MatchingRunOptions& o, const OptionValue& v) {
        const bool* keep = std::get_if<bool>(&v);
        if (!keep) throw Error("", "", "keep_occluded", "expected a flag");
        o.sampling.leaveOutOccluded = !*keep;
      });
}

OptionSet<MatchingRunOptions> declare() {
  OptionSet<MatchingRunOptions> s;
  declareMatching(s);
  declareSampling(s);
  return s;
}

}  // namespace

OptionSet<MatchingRunOptions>& matchingRunOptionSet() {
  static OptionSet<MatchingRunOptions> set = declare();
  return set;
}

std::vector<DescriptorKind> descriptorsOf(const MatchingRunOptions& o) {
  return o.allMethods ? allDescriptors() : o.descriptors;
}

void checkMatchingRunOptions(const MatchingRunOptions& o) {
  if (descriptorsOf(o).empty()) throw Error("", "", "descriptor", "choose at least one descriptor");
  matchingRunOptionSet().check(o);
  for (DescriptorKind kind : descriptorsOf(o)) {
    DescriptorOptions check;
    check.kind = kind;
    check.histogramBins = o.bins;
    checkDescriptorOptions(check);
  }
  if (o.distance && !o.allMethods &&
      std::none_of(o.descriptors.begin(), o.descriptors.end(), [&](DescriptorKind k) { return distanceApplies(k, *o.distance); })) {
    std::string names;
    for (DescriptorKind k : o.descriptors) names += (names.empty() ? "" : ", ") + std::string(descriptorName(k));
    throw Error("", "", "distance",
                std::string(distanceName(*o.distance)) + " does not apply to " + names +
                    " (histograms: correlation, chi-square, intersection, bhattacharyya; SIFT/SURF: euclidean)");
  }
  parseTheta(o.theta, "theta");
  checkPersonSamplingOptions(o.sampling);
}

}  // namespace mvreid
