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

#include "cli/cli_options.hpp"
#include "cli/command.hpp"
#include "cli/mpi_work_sharing.hpp"
#include "dataset/dataset.hpp"
#include "fusion/fusion_summary.hpp"
#include "fusion/fusion_result_io.hpp"
#include "fusion/fused_pose.hpp"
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

struct FuseCliOptions {
  std::string dataset, framesets, output;
  bool framesetsGiven = false, quiet = false;
};

void runFuse(const FuseCliOptions& o, FusionRunOptions run) {
  if (o.framesetsGiven) checkIndexList(o.framesets, "--framesets");
  run.output = o.output;
  checkFusionRunOptions(run);  // before the dataset is read, so option errors come first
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
  const FusionRun done = fuseDataset(dataset, run, sharing, progress);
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
            {"method", fusionMethodName(run.fusion.method)},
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
  auto o = std::make_shared<FuseCliOptions>();
  CLI::App* cmd = app.add_subcommand("fuse", "Fuse 2D pose candidates of every view into 3D people (§2.3)");
  cmd->add_option("--dataset,-d", o->dataset, "Dataset folder")->required();
  // Every option of the run, from its one declaration (pipeline/fusion_run_options.hpp).
  auto flags = std::make_shared<OptionFlags<FusionRunOptions>>(cmd, fusionRunOptionSet());
  CLI::Option* framesets = cmd->add_option("--framesets", o->framesets, "Frame-set indices, e.g. 0-4,7 (default all)");
  cmd->add_option("--output,-o", o->output, "Results file (JSON), rewritten after every frame-set")
      ->required()
      ->check(outputFile(false));
  cmd->add_flag("--quiet,-q", o->quiet, "No progress bar on stderr");
  cmd->callback([o, flags, framesets] {
    o->framesetsGiven = framesets->count() > 0;
    FusionRunOptions run;
    flags->apply(run);
    runFuse(*o, std::move(run));
  });
}

}  // namespace
MVREID_CLI_COMMAND(setupFuse);
}  // namespace mvreid::cli
