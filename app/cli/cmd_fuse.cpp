// mvreid fuse: the fusion run of core/pipeline (per frame-set, candidates per view from the
// parts-based detector, the simulated one or imported detections, people associated across views and fused) with a
// progress bar on stderr. Ctrl-C cancels it between views; the results file, rewritten after
// every frame-set, stays valid ("complete": false).

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "cli/command.hpp"
#include "cli/mpi_work_sharing.hpp"
#include "dataset/dataset.hpp"
#include "fusion/fusion_summary.hpp"
#include "fusion/fusion_result_io.hpp"
#include "pipeline/fusion_run.hpp"
#include "tracking/bone_lengths.hpp"
#include "tracking/tracking_options.hpp"
#include "util/error.hpp"
#include "util/index_list.hpp"
#include "util/progress.hpp"

namespace mvreid::cli {
namespace {

void drawProgress(std::size_t done, std::size_t total, const std::string& label) {
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::cerr << "\rfuse [" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << done << "/"
            << total << " " << label << "   " << std::flush;
  if (done == total) std::cerr << "\n";
}

// How the MRE searches of the run went: the people each search found, how many of them are
// proven to have the smallest error, and the largest gap to a proven lower bound.
nlohmann::json searchSummary(const FusionResults& results) {
  int exact = 0, fast = 0, certified = 0;
  double maxGap = 0.0;
  for (const auto& f : results.framesets)
    for (const auto& p : f.people) {
      if (p.pose.method != FusionMethod::MinimumReprojectionError) continue;
      (p.pose.search == MreSearchMode::Fast ? fast : exact) += 1;
      certified += p.pose.searchCertified;
      maxGap = std::max(maxGap, p.pose.searchGapPx);
    }
  return {{"mode", mreSearchModeName(results.options.search)},
          {"people_exact", exact},
          {"people_fast", fast},
          {"certified", certified},
          {"max_gap_px", maxGap}};
}

// Tracking: per track its length, fillings and, for the limb bones, how much their lengths vary
// (coefficient of variation) and the reprojection error, as fused and once tracked.
nlohmann::json trackingSummary(const FusionResults& results) {
  if (results.tracking.is_null()) return nullptr;
  nlohmann::json tracks = nlohmann::json::array();
  for (const TrackRecord& t : results.tracks) {
    nlohmann::json fused = nlohmann::json::object(), tracked = nlohmann::json::object();
    for (int b : limbBones()) {
      const auto shown = [](const std::vector<double>& v, int i) {
        return i < static_cast<int>(v.size()) && std::isfinite(v[i]) ? nlohmann::json(v[i]) : nlohmann::json(nullptr);
      };
      fused[boneName(b)] = shown(t.boneCvFused, b);
      tracked[boneName(b)] = shown(t.boneCvTracked, b);
    }
    tracks.push_back({{"track", t.track},
                      {"first_frameset", t.firstFrameset},
                      {"last_frameset", t.lastFrameset},
                      {"framesets", t.framesets},
                      {"filled", t.filled},
                      {"limb_bone_cv_fused", std::move(fused)},
                      {"limb_bone_cv", std::move(tracked)},
                      {"reprojection_px", {{"fused", t.reprojectionFusedPx}, {"tracked", t.reprojectionTrackedPx}}}});
  }
  return {{"tracks", results.tracks.size()}, {"per_track", std::move(tracks)}};
}

// Core names the fields of TrackingOptions; the user knows them by their flags.
Error withTrackingFlag(const Error& e) {
  static const std::map<std::string, std::string> flags = {
      {"gate_m", "--gate"},      {"max_speed_mps", "--max-speed"}, {"max_gap", "--max-gap"},
      {"filter", "--filter"},    {"cutoff_hz", "--cutoff"},        {"min_cutoff_hz", "--cutoff"},
      {"order", "--order"},      {"beta", "--beta"},               {"derivative_cutoff_hz", "--derivative-cutoff"},
      {"bone_prior", "--bone-prior"}, {"bone_tolerance_m", "--bone-tolerance"},
      {"consistent_facing", "--consistent-facing"}, {"facing_window_s", "--facing-window"}};
  const auto it = flags.find(e.field());
  if (!e.file().empty() || it == flags.end()) return e;
  return Error(e.file(), e.item(), it->second, e.reason());
}

struct FuseOptions {
  std::string dataset, method = "mre", search = "auto", detector = "simulated", model, framesets, output, up;
  int k = 10, minViews = 0;
  bool flip = false, robust = false, robustJoints = false, floorPass = false, noHiddenPairs = false, quiet = false;
  double noise = 4.0, swap = 0.1, outlier = 0.05;
  std::uint64_t seed = 1;
  DetectOptions pbd = defaultFusionDetectOptions();
  std::optional<double> nms;  // none: no suppression
  bool framesetsGiven = false;
  // Detector options on the command line, for the check that they fit the detector.
  std::string source;
  double minConfidence = kDefaultMinConfidence;
  std::vector<std::string> pbdOptionsGiven, simulatedOptionsGiven, importedOptionsGiven;
  TrackingOptions tracking;
  std::string filter = "none";
  std::vector<std::string> trackingOptionsGiven;
};

void runFuse(const FuseOptions& o) {
  FusionRunOptions run;
  if (!o.tracking.enabled && !o.trackingOptionsGiven.empty())
    throw Error("", "", o.trackingOptionsGiven.front(), "applies with --track only");
  run.tracking = o.tracking;
  run.tracking.filter = temporalFilterFromName(o.filter, "--filter");
  const auto given = [&](const char* flag) {
    return std::find(o.trackingOptionsGiven.begin(), o.trackingOptionsGiven.end(), flag) != o.trackingOptionsGiven.end();
  };
  if (given("--cutoff") && run.tracking.filter == TemporalFilter::None)
    throw Error("", "", "--cutoff", "applies with --filter butterworth or one-euro only");
  if (given("--order") && run.tracking.filter != TemporalFilter::Butterworth)
    throw Error("", "", "--order", "applies with --filter butterworth only");
  for (const char* flag : {"--beta", "--derivative-cutoff"})
    if (given(flag) && run.tracking.filter != TemporalFilter::OneEuro)
      throw Error("", "", flag, "applies with --filter one-euro only");
  if (given("--bone-tolerance") && !run.tracking.bonePrior)
    throw Error("", "", "--bone-tolerance", "applies with --bone-prior only");
  if (given("--facing-window") && !run.tracking.consistentFacing)
    throw Error("", "", "--facing-window", "applies with --consistent-facing only");
  // One cut-off flag: Butterworth's cut-off, or One-Euro's cut-off of a still joint.
  if (run.tracking.filter == TemporalFilter::OneEuro && given("--cutoff")) run.tracking.oneEuro.minCutoffHz = o.tracking.cutoffHz;
  run.fusion.fusion.method = fusionMethodFromName(o.method, "--method");
  run.fusion.fusion.k = o.k;
  run.fusion.fusion.search = mreSearchModeFromName(o.search, "--search");
  if (run.fusion.fusion.search == MreSearchMode::BruteForce)
    throw Error("", "", "--search", "expected exact, fast or auto, got \"" + o.search + "\"");
  run.fusion.fusion.flipAware = o.flip;
  run.fusion.fusion.robust = o.robust;
  run.fusion.fusion.robustJoints = o.robustJoints;
  run.floorPass = o.floorPass;
  run.fusion.association.minViews = o.minViews;
  run.fusion.association.hiddenPairs = !o.noHiddenPairs;
  if (!o.up.empty()) run.up = worldAxisFromName(o.up, "--up");
  run.detector = fusionDetectorFromName(o.detector, "--detector");
  run.model = o.model;
  if (run.detector != FusionDetector::Pbd && !o.pbdOptionsGiven.empty())
    throw Error("", "", o.pbdOptionsGiven.front(), "applies to --detector pbd only");
  if (run.detector != FusionDetector::Simulated && !o.simulatedOptionsGiven.empty())
    throw Error("", "", o.simulatedOptionsGiven.front(), "applies to --detector simulated only");
  if (run.detector != FusionDetector::Imported && !o.importedOptionsGiven.empty())
    throw Error("", "", o.importedOptionsGiven.front(), "applies to --detector imported only");
  run.source = o.source;
  run.minConfidence = o.minConfidence;
  run.pbd = o.pbd;
  run.pbd.nms = o.nms.has_value();
  if (run.pbd.nms) run.pbd.nmsOverlap = *o.nms;
  run.simulated.noisePixels = o.noise;
  run.simulated.swapProbability = o.swap;
  run.simulated.outlierProbability = o.outlier;
  run.simulated.seed = o.seed;
  if (o.framesetsGiven) checkIndexList(o.framesets, "--framesets");
  run.output = o.output;
  try {
    checkFusionRunOptions(run);  // before the dataset is read, so option errors come first
  } catch (const Error& e) {
    throw withTrackingFlag(e);
  }
  const Dataset dataset = loadDataset(o.dataset);
  if (o.framesetsGiven) {
    const std::vector<int> available = frameSetIndices(dataset);
    run.framesets = parseIndexList(o.framesets, "--framesets", &available, "frame-set");
  }

  WorkSharing& sharing = workSharing();
  Progress progress;
  progress.cancel = interruptFlag();
  if (!o.quiet && sharing.rank() == 0) progress.report = drawProgress;
  const auto start = std::chrono::steady_clock::now();
  const FusionRun done = [&] {
    try {
      return fuseDataset(dataset, run, sharing, progress);
    } catch (const Error& e) {
      throw withTrackingFlag(e);
    }
  }();
  if (sharing.rank() != 0) return;  // rank 0 gathers, writes and reports
  if (done.cancelled) {
    if (!o.quiet) std::cerr << "\n";
    std::cerr << "mvreid: interrupted after " << done.results.framesets.size() << " of " << done.selected
              << " frame-sets; " << o.output << " holds them (\"complete\": false)\n";
    throw Cancelled();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json summary = {{"output", o.output},
            {"detector", done.results.detector},
            {"method", o.method},
            {"framesets", done.results.framesets.size()},
            {"people", done.people()},
            {"search", searchSummary(done.results)},
            {"floor", floorSummaryToJson(summarizeFusionResults(done.results))},
            {"tracking", trackingSummary(done.results)},
            {"seconds", seconds}};
  if (sharing.ranks() > 1) summary["ranks"] = sharing.ranks();
  emitJson(summary, "-");
}

void setupFuse(CLI::App& app) {
  auto o = std::make_shared<FuseOptions>();
  CLI::App* cmd = app.add_subcommand("fuse", "Fuse 2D pose candidates of every view into 3D people (§2.3)");
  cmd->add_option("--dataset,-d", o->dataset, "Dataset folder")->required();
  cmd->add_option("--method,-m", o->method, "best | centroid | mre")->capture_default_str();
  cmd->add_option("--k", o->k, "Candidates per person and view")->capture_default_str();
  cmd->add_option("--search", o->search,
                  "mre: exact | fast | auto. exact: branch and bound, proven minimal; fast: polynomial in views and "
                  "candidates, proven minimal when a short exact check closes the gap; auto: exact up to " +
                      std::to_string(kAutoExactTuples) + " tuples")
      ->capture_default_str();
  cmd->add_flag("--flip", o->flip, "Also try every candidate with left and right exchanged");
  cmd->add_flag("--robust", o->robust, "Drop a view whose error dominates (3 or more views)");
  cmd->add_flag("--robust-joints", o->robustJoints,
                "Per joint seen in 3 or more views, leave out the view that dominates its error (e.g. an ankle "
                "put on the knee of a person whose legs leave the image)");
  cmd->add_flag("--floor-pass", o->floorPass,
                "Fuse twice: find the floor under the people of the first fusion, then fuse every frame-set again "
                "on it (legs that do not reach it left out, people who do not stand on it refused)");
  cmd->add_option("--min-views", o->minViews,
                  "Views a person must be seen in (0: 3 on rigs of 4 or more cameras, else 2)")
      ->capture_default_str();
  cmd->add_flag("--no-hidden-pairs", o->noHiddenPairs,
                "With a floor and 3 or more views asked for: no people of 2 views (by default taken after the "
                "others when every other view that could see them has a free candidate on them or a nearer person "
                "over them)");
  cmd->add_option("--up", o->up,
                  "The calibration world's up axis (x, y, z, -x, -y, -z; e.g. -y for CMU Panoptic, z for Pose2Sim): "
                  "the floor is levelled along it (default: up from the people)");
  cmd->add_option("--detector", o->detector,
                  "pbd | simulated | imported (detections of other tools, see `mvreid import detections`)")
      ->capture_default_str();
  cmd->add_option("--model", o->model, "Parts model (.mat) for --detector pbd");
  // The detector's options, named as in `mvreid detect`.
  std::vector<CLI::Option*> pbdOptions{
      cmd->add_option("--candidates", o->pbd.topK, "pbd: candidates kept per view before grouping")->capture_default_str(),
      cmd->add_option("--threshold", o->pbd.threshold, "pbd: root score threshold")->capture_default_str(),
      cmd->add_option("--nms", o->nms, "pbd: non-maximum suppression with this overlap (the original uses 0.1)"),
      cmd->add_option("--target-width", o->pbd.targetWidth, "pbd: downscale target width")->capture_default_str(),
      cmd->add_option("--target-height", o->pbd.targetHeight, "pbd: downscale target height")->capture_default_str(),
      cmd->add_option("--scales", o->pbd.scales,
                      "pbd: detection sizes relative to the target, e.g. 1,1.5 for small or distant people in HD views")
          ->delimiter(',')
          ->capture_default_str(),
      cmd->add_option("--threads", o->pbd.threads, "pbd: detection threads")->capture_default_str()};
  std::vector<CLI::Option*> simulatedOptions{
      cmd->add_option("--noise", o->noise, "simulated: pixel noise (standard deviation)")->capture_default_str(),
      cmd->add_option("--swap", o->swap, "simulated: left/right swap probability")->capture_default_str(),
      cmd->add_option("--outlier", o->outlier, "simulated: outlier probability per joint")->capture_default_str(),
      cmd->add_option("--seed", o->seed, "simulated: random seed")->check(wholeNumberAtLeast(0))->capture_default_str()};
  std::vector<CLI::Option*> importedOptions{
      cmd->add_option("--source", o->source, "imported: detection source of the dataset (default: the only one)"),
      cmd->add_option("--min-confidence", o->minConfidence, "imported: joints below this confidence are left out")
          ->capture_default_str()};
  cmd->add_flag("--track", o->tracking.enabled,
                "Follow people over the frame-sets: a track id per person, gaps filled, filters and priors per track");
  std::vector<CLI::Option*> trackingOptions{
      cmd->add_option("--gate", o->tracking.gateMetres,
                      "track: metres a person may be from where the track is expected (plus --max-speed per second "
                      "unseen)")
          ->capture_default_str(),
      cmd->add_option("--max-speed", o->tracking.maxSpeed, "track: fastest motion in metres per second")
          ->capture_default_str(),
      cmd->add_option("--max-gap", o->tracking.maxGap,
                      "track: frame-sets a track may miss; joints and people missing this long are filled in")
          ->capture_default_str(),
      cmd->add_option("--filter", o->filter,
                      "track: butterworth (zero-lag, forward-backward) | one-euro (causal, for live use) | none")
          ->capture_default_str(),
      cmd->add_option("--cutoff", o->tracking.cutoffHz,
                      "track: Butterworth cut-off in Hz, below half the frame-set rate (default 6); with one-euro "
                      "the cut-off of a still joint (default 1)"),
      cmd->add_option("--order", o->tracking.order, "track: Butterworth order of each pass")->capture_default_str(),
      cmd->add_option("--beta", o->tracking.oneEuro.beta, "track: One-Euro cut-off added per m/s of speed")
          ->capture_default_str(),
      cmd->add_option("--derivative-cutoff", o->tracking.oneEuro.derivativeCutoffHz,
                      "track: One-Euro cut-off of its speed estimate in Hz")
          ->capture_default_str(),
      cmd->add_flag("--bone-prior", o->tracking.bonePrior,
                    "track: fuse again with each track's median bone lengths as a soft prior"),
      cmd->add_option("--bone-tolerance", o->tracking.boneToleranceMetres,
                      "track: metres off its length at which a bone costs as much as a typical observation's error")
          ->capture_default_str(),
      cmd->add_flag("--consistent-facing", o->tracking.consistentFacing,
                    "track: exchange left and right where that keeps the person facing the way they face "
                    "in the frame-sets around (flip-aware fusion cannot tell)"),
      cmd->add_option("--facing-window", o->tracking.facingWindowSeconds,
                      "track: seconds around a frame-set whose facings it must agree with")
          ->capture_default_str()};
  CLI::Option* framesets = cmd->add_option("--framesets", o->framesets, "Frame-set indices, e.g. 0-4,7 (default all)");
  cmd->add_option("--output,-o", o->output, "Results file (JSON), rewritten after every frame-set")
      ->required()
      ->check(outputFile(false));
  cmd->add_flag("--quiet,-q", o->quiet, "No progress bar on stderr");
  cmd->callback([o, pbdOptions, simulatedOptions, importedOptions, trackingOptions, framesets] {
    o->framesetsGiven = framesets->count() > 0;
    auto given = [](const std::vector<CLI::Option*>& options) {
      std::vector<std::string> names;
      for (const CLI::Option* opt : options)
        if (opt->count() > 0) names.push_back(opt->get_name());
      return names;
    };
    o->pbdOptionsGiven = given(pbdOptions);
    o->simulatedOptionsGiven = given(simulatedOptions);
    o->importedOptionsGiven = given(importedOptions);
    o->trackingOptionsGiven = given(trackingOptions);
    runFuse(*o);
  });
}

}  // namespace
MVREID_CLI_COMMAND(setupFuse);
}  // namespace mvreid::cli
