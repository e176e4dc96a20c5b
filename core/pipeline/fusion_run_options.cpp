#include "pipeline/fusion_run_options.hpp"

#include <cmath>

#include "detection/simulated_detector.hpp"
#include "fusion/floor_plane.hpp"
#include "fusion/fused_pose.hpp"
#include "fusion/mre_search.hpp"
#include "util/error.hpp"
#include "util/limits.hpp"

namespace mvreid {
namespace {

void declareFusion(OptionSet<FusionRunOptions>& s) {
  const std::string g = MVREID_OPTION_TEXT("options", "Fusion");
  s.addChoice(
      option("method", OptionKind::Choice, g, MVREID_OPTION_TEXT("options", "Method"),
             MVREID_OPTION_TEXT("options", "How each person's views are fused (§2.3)"))
          .withChoices({{"best", MVREID_OPTION_TEXT("options", "Best detections")},
                        {"centroid", MVREID_OPTION_TEXT("options", "Parts-cluster centroids")},
                        {"mre", MVREID_OPTION_TEXT("options", "Minimum reprojection error (MRE)")}})
          .onCommandLine("method", 'm')
          .recordedIn("fusion")
          .describedAs("%1", true),
      [](auto& r) -> auto& { return r.fusion.method; }, fusionMethodName,
      [](const std::string& t, const std::string& f) { return fusionMethodFromName(t, f); });
  s.add(
      option("flip_aware", OptionKind::Flag, g, MVREID_OPTION_TEXT("options", "Flip-aware"),
             MVREID_OPTION_TEXT("options", "Also try every candidate with left and right exchanged"))
          .onCommandLine("flip")
          .savedAs("flip")
          .appliesWith("method", {"best", "mre"})
          .recordedIn("fusion")
          .describedAs("+flip"),
      [](auto& r) -> auto& { return r.fusion.flipAware; });
  s.add(
      option("robust", OptionKind::Flag, g, MVREID_OPTION_TEXT("options", "Robust views"),
             MVREID_OPTION_TEXT("options", "Drop a view whose error dominates (3 or more views)"))
          .recordedIn("fusion")
          .describedAs("+robust"),
      [](auto& r) -> auto& { return r.fusion.robust; });
  s.add(
      option("floor_pass", OptionKind::Flag, g, MVREID_OPTION_TEXT("options", "Fuse on the floor"),
             MVREID_OPTION_TEXT(
                 "options",
                 "Fuse twice: find the floor under the people of the first fusion, then fuse every frame-set "
                 "again on it (legs that do not reach it left out, people who do not stand on it refused)"))
          .recordedIn("fusion")
          .describedAs("+floor"),
      [](auto& r) -> auto& { return r.floorPass; });
  s.add(
      option("robust_joints", OptionKind::Flag, g, MVREID_OPTION_TEXT("options", "Robust joints"),
             MVREID_OPTION_TEXT(
                 "options",
                 "Per joint seen in 3 or more views, leave out the view that dominates its error (e.g. an ankle "
                 "put on the knee of a person whose legs leave the image)"))
          .recordedIn("fusion")
          .describedAs("+robust-joints"),
      [](auto& r) -> auto& { return r.fusion.robustJoints; });
  s.add(
      option("facing", OptionKind::Choice, g, MVREID_OPTION_TEXT("options", "Facing"),
             MVREID_OPTION_TEXT(
                 "options",
                 "Which evidence decides the way each person faces (faces in the head region, face keypoints of "
                 "imported detections, the direction of travel of a track): a person it says is mirrored has left "
                 "and right exchanged as a whole"))
          .withChoices({{"all", MVREID_OPTION_TEXT("options", "All that apply")},
                        {"none", MVREID_OPTION_TEXT("options", "None (as fused)")},
                        {"faces", MVREID_OPTION_TEXT("options", "Faces")},
                        {"keypoints", MVREID_OPTION_TEXT("options", "Face keypoints")},
                        {"motion", MVREID_OPTION_TEXT("options", "Direction of travel")}}),
      [](const FusionRunOptions& r) -> OptionValue { return facingCuesName(r.facing); },
      [](FusionRunOptions& r, const OptionValue& v) {
        const std::string* cues = std::get_if<std::string>(&v);
        const FacingOptions chosen = facingOptionsFromName(cues ? *cues : std::string("all"), "facing");
        r.facing.faces = chosen.faces;
        r.facing.keypoints = chosen.keypoints;
        r.facing.motion = chosen.motion;
      });
  s.add(
      option("k", OptionKind::Integer, g, MVREID_OPTION_TEXT("options", "Candidates per view (k)"),
             MVREID_OPTION_TEXT("options", "Candidates per person and view"))
          .inRange(1, kMaxFusionCandidates)
          .appliesWith("method", {"centroid", "mre"})
          .recordedIn("fusion")
          .describedAs("k=%1", true),
      [](auto& r) -> auto& { return r.fusion.k; });
  s.add(
      option("up", OptionKind::Choice, g, MVREID_OPTION_TEXT("options", "World up"),
             MVREID_OPTION_TEXT(
                 "options",
                 "The calibration world's up axis (e.g. -y for CMU Panoptic, z for Pose2Sim): the floor is levelled "
                 "along it"))
          .withChoices({{"x", "x"}, {"y", "y"}, {"z", "z"}, {"-x", "-x"}, {"-y", "-y"}, {"-z", "-z"}})
          .unsetMeans(MVREID_OPTION_TEXT("options", "from the people"))
          .describedAs("up %1"),
      [](const FusionRunOptions& r) -> OptionValue { return r.up ? OptionValue(worldAxisName(*r.up)) : OptionValue(); },
      [](FusionRunOptions& r, const OptionValue& v) {
        if (const std::string* axis = std::get_if<std::string>(&v))
          r.up = worldAxisFromName(*axis, "up");
        else
          r.up.reset();
      });
  s.add(
      option(
          "min_views", OptionKind::Integer, g, MVREID_OPTION_TEXT("options", "Minimum views"),
          MVREID_OPTION_TEXT("options", "Views a person must be seen in (0: 3 on rigs of 4 or more cameras, else 2)"))
          .inRange(0, std::nullopt)
          .minimumMeans(MVREID_OPTION_TEXT("options", "automatic"))
          .describedAs("min views %1"),
      [](auto& r) -> auto& { return r.association.minViews; });
  s.add(
      option("hidden_pairs", OptionKind::Flag, g, MVREID_OPTION_TEXT("options", "Two-view people behind others"),
             MVREID_OPTION_TEXT(
                 "options",
                 "With a floor and 3 or more views asked for: also people seen in 2 views whom every other view "
                 "that could see them explains (a free candidate on them, or a nearer person over them)"))
          .describedAs("no hidden pairs"),
      [](auto& r) -> auto& { return r.association.hiddenPairs; });
  s.addChoice(
      option("search", OptionKind::Choice, g, MVREID_OPTION_TEXT("options", "MRE search"),
             MVREID_OPTION_TEXT(
                 "options",
                 "exact: branch and bound, proven minimal; fast: polynomial in views and candidates, proven "
                 "minimal when a short exact check closes the gap; auto: exact on small search spaces, fast "
                 "beyond"))
          .withChoices({{"auto", MVREID_OPTION_TEXT("options", "Auto (exact on small spaces)")},
                        {"exact", MVREID_OPTION_TEXT("options", "Exact")},
                        {"fast", MVREID_OPTION_TEXT("options", "Fast (large rigs)")}})
          .appliesWith("method", {"mre"})
          .recordedIn("fusion"),
      [](auto& r) -> auto& { return r.fusion.search; }, mreSearchModeName,
      [](const std::string& t, const std::string& f) {
        const MreSearchMode mode = mreSearchModeFromName(t, f);
        if (mode == MreSearchMode::BruteForce)
          throw Error("", "", f, "expected auto, exact or fast but got \"" + t + "\"");
        return mode;
      });
}

void declareDetector(OptionSet<FusionRunOptions>& s) {
  const std::string g = MVREID_OPTION_TEXT("options", "Detector");
  s.addChoice(
      option("detector", OptionKind::Choice, g, MVREID_OPTION_TEXT("options", "Detector"),
             MVREID_OPTION_TEXT(
                 "options",
                 "Where each view's 2D candidates come from: the parts-based detector, a simulation from the "
                 "annotations, or detections of other tools (see `mvreid import detections`)"))
          .withChoices({{"simulated", MVREID_OPTION_TEXT("options", "Simulated (from the annotations)")},
                        {"pbd", MVREID_OPTION_TEXT("options", "Parts-based detector (PBD)")},
                        {"imported", MVREID_OPTION_TEXT("options", "Imported detections")}})
          .describedAs(", %1", true),
      [](auto& r) -> auto& { return r.detector; }, fusionDetectorName,
      [](const std::string& t, const std::string& f) { return fusionDetectorFromName(t, f); });
  s.add(
      option("source", OptionKind::Choice, g, MVREID_OPTION_TEXT("options", "Detections"),
             MVREID_OPTION_TEXT("options", "The dataset's source of imported detections (default: the only one)"))
          .unsetMeans(MVREID_OPTION_TEXT("options", "the only one"))
          .appliesWith("detector", {"imported"})
          .recordedIn("detector_options")
          .describedAs(":%1"),
      [](const FusionRunOptions& r) -> OptionValue { return r.source.empty() ? OptionValue() : r.source; },
      [](FusionRunOptions& r, const OptionValue& v) {
        const std::string* t = std::get_if<std::string>(&v);
        r.source = t ? *t : std::string();
      });
  s.add(
      option("min_confidence", OptionKind::Number, g, MVREID_OPTION_TEXT("options", "Minimum confidence"),
             MVREID_OPTION_TEXT("options", "Imported joints below this confidence are left out"))
          .inRange(0, 1)
          .appliesWith("detector", {"imported"})
          .recordedIn("detector_options"),
      [](auto& r) -> auto& { return r.minConfidence; });
  s.add(
      option("model", OptionKind::Path, g, MVREID_OPTION_TEXT("options", "Model"),
             MVREID_OPTION_TEXT("options", "Parts model (.mat) of the original release, e.g. PARSE_model.mat"))
          .choosingFiles(MVREID_OPTION_TEXT("options", "MATLAB models (*.mat)"))
          .appliesWith("detector", {"pbd"})
          .recordedIn("detector_options")
          .describedAs("%1", true),
      [](auto& r) -> auto& { return r.model; });
  s.include(detectOptionSet(), [](auto& r) -> auto& { return r.pbd; }, {{"detector", {"pbd"}}});
  s.include(simulatedDetectorOptionSet(), [](auto& r) -> auto& { return r.simulated; }, {{"detector", {"simulated"}}});
}

OptionSet<FusionRunOptions> declare() {
  OptionSet<FusionRunOptions> s;
  declareFusion(s);
  s.include(
      trackingOptionSet(), [](auto& r) -> auto& { return r.tracking; });
  declareDetector(s);
  return s;
}

}  // namespace

DetectorSpec FusionRunOptions::detectorSpec() const {
  DetectorSpec spec = *this;
  spec.simulated.k = fusion.k;
  return spec;
}

OptionSet<FusionRunOptions>& fusionRunOptionSet() {
  static OptionSet<FusionRunOptions> set = declare();
  return set;
}

FusionRunOptions fusionRunOptionsOf(const FusionResults& results) {
  FusionRunOptions r;
  r.fusion = results.options;
  r.floorPass = results.floorPass;
  r.up = results.up;
  r.association.minViews = results.minViews;
  r.association.hiddenPairs = results.hiddenPairs;
  const std::string& detector = results.detector;
  r.detector = detector == "pbd"                    ? FusionDetector::Pbd
               : detector.rfind("imported", 0) == 0 ? FusionDetector::Imported
                                                    : FusionDetector::Simulated;
  Json sections = results.recordedOptions;
  sections["detector_options"] = results.detectorOptions;
  if (results.tracking.is_object()) {
    r.tracking.enabled = true;
    sections["tracking"] = results.tracking;
  }
  fusionRunOptionSet().applyRecorded(r, sections, "");
  // The cues the run applied, in its "facing" section (none without one).
  const FacingOptions cues = results.facing.is_object() && results.facing.contains("cues") &&
                                     results.facing["cues"].is_string()
                                 ? facingOptionsFromName(results.facing["cues"].get<std::string>(), "facing")
                                 : facingOptionsFromName("none", "facing");
  r.facing.faces = cues.faces;
  r.facing.keypoints = cues.keypoints;
  r.facing.motion = cues.motion;
  return r;
}

void checkFusionRunOptions(const FusionRunOptions& options) {
  if (options.fusion.k < 1) throw Error("", "", "k", "expected at least 1 candidate per view");
  if (options.fusion.k > kMaxFusionCandidates)
    throw Error("", "", "k",
                "expected at most " + std::to_string(kMaxFusionCandidates) + " candidates per view but got " +
                    std::to_string(options.fusion.k));
  const int minViews = options.association.minViews;
  if (minViews < 0 || minViews == 1)
    throw Error("", "", "min_views", "expected 0 (automatic) or at least 2 views but got " + std::to_string(minViews));
  if (options.up && !(std::abs(options.up->norm() - 1.0) < 1e-6))
    throw Error("", "", "up", "expected a unit direction (the world's up axis)");
  if (!(options.legTolerance > 0.0) || !std::isfinite(options.legTolerance))
    throw Error("", "", "leg_tolerance", "expected a positive fraction of the person's height");
  checkDetectorSpec(options.detectorSpec());
  checkTrackingOptions(options.tracking);
  fusionRunOptionSet().check(options);  // what the rules above do not say in their own words
}

}  // namespace mvreid
