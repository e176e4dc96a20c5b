// mvreid fuse: per frame-set, 2D candidates per view (the parts-based detector or the
// simulated one), grouped into people, associated across views and fused (best | centroid |
// mre). The results file is rewritten atomically after every frame-set, so Ctrl-C leaves a
// valid partial file ("complete": false).

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "cli/command.hpp"
#include "util/index_list.hpp"
#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "dataset/simulated_detector.hpp"
#include "fusion/fusion_result_io.hpp"
#include "fusion/person_association.hpp"
#include "pose/parts_detector.hpp"
#include "pose/parts_model.hpp"
#include "util/error.hpp"
#include "util/progress.hpp"

namespace mvreid::cli {
namespace {

std::atomic<bool> gInterrupted{false};
extern "C" void onInterrupt(int) { gInterrupted.store(true); }

// Restores the previous SIGINT handler when the command ends.
class InterruptGuard {
public:
  InterruptGuard() { previous_ = std::signal(SIGINT, onInterrupt); }
  ~InterruptGuard() { std::signal(SIGINT, previous_); }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

private:
  void (*previous_)(int) = SIG_DFL;
};

void drawProgress(std::size_t done, std::size_t total, const std::string& label) {
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::cerr << "\rfuse [" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << done << "/"
            << total << " " << label << "   " << std::flush;
  if (done == total) std::cerr << "\n";
}

struct FuseOptions {
  std::string dataset, method = "mre", detector = "simulated", model, framesets, output;
  int k = 10;
  bool flip = false, robust = false, quiet = false;
  double noise = 4.0, swap = 0.1, outlier = 0.05;
  std::uint64_t seed = 1;
  int candidates = 200;
};

void runFuse(const FuseOptions& o) {
  FrameSetFusionOptions fusion;
  fusion.fusion.method = fusionMethodFromName(o.method, "--method");
  fusion.fusion.k = o.k;
  fusion.fusion.flipAware = o.flip;
  fusion.fusion.robust = o.robust;
  if (o.k < 1) throw Error("", "", "--k", "expected at least 1 candidate per view");
  if (o.detector != "simulated" && o.detector != "pbd")
    throw Error("", "", "--detector", "expected pbd or simulated but got \"" + o.detector + "\"");
  if (o.detector == "pbd" && o.model.empty()) throw Error("", "", "--model", "--detector pbd needs --model MODEL.mat");

  const Dataset dataset = loadDataset(o.dataset);
  std::vector<const FrameSet*> selected;
  if (o.framesets.empty()) {
    for (const auto& f : dataset.framesets) selected.push_back(&f);
  } else {
    for (int index : parseIndexList(o.framesets, "--framesets")) {
      const FrameSet* f = dataset.findFrameSet(index);
      if (!f)
        throw Error((dataset.folder / kDatasetFileName).string(), "frame-set " + std::to_string(index), "--framesets",
                    "no such frame-set in the dataset");
      selected.push_back(f);
    }
  }

  std::optional<Annotations> truth;
  SimulatedDetectorOptions simulated;
  std::unique_ptr<PartsDetector> pbd;
  DetectOptions detect;
  FusionResults results;
  if (o.detector == "simulated") {
    const auto path = dataset.folder / kAnnotationsFileName;
    if (!std::filesystem::exists(path))
      throw Error(path.string(), "", "", "the simulated detector needs the ground-truth annotations of the dataset");
    truth = loadAnnotations(path);
    simulated.k = o.k;
    simulated.noisePixels = o.noise;
    simulated.swapProbability = o.swap;
    simulated.outlierProbability = o.outlier;
    simulated.seed = o.seed;
    results.detector = kSimulatedDetectorName;
    results.detectorOptions = simulatedDetectorOptionsToJson(simulated);
  } else {
    pbd = std::make_unique<PartsDetector>(readPartsModel(o.model));
    detect.topK = o.candidates;
    results.detector = "pbd";
    results.detectorOptions = {{"model", std::filesystem::path(o.model).filename().string()},
                               {"candidates", o.candidates},
                               {"threshold", detect.threshold},
                               {"target_width", detect.targetWidth},
                               {"target_height", detect.targetHeight}};
  }
  results.dataset = dataset.name.empty() ? dataset.folder.filename().string() : dataset.name;
  if (dataset.isSynthetic()) results.dataset += " (" + dataset.synthetic + ")";
  results.options = fusion.fusion;
  results.cameras = dataset.cameras;
  results.complete = false;
  saveFusionResults(results, o.output);  // a valid (empty) file from the start

  InterruptGuard guard;
  gInterrupted.store(false);
  Progress progress;
  progress.cancel = &gInterrupted;
  if (!o.quiet) progress.report = drawProgress;
  const auto start = std::chrono::steady_clock::now();
  std::size_t people = 0;
  for (std::size_t i = 0; i < selected.size(); ++i) {
    const FrameSet& fs = *selected[i];
    progress(i, selected.size(), "frame-set " + std::to_string(fs.index));
    std::vector<ViewCandidates> candidates(dataset.cameras.size());
    std::vector<std::vector<std::string>> owner(dataset.cameras.size());
    for (std::size_t v = 0; v < dataset.cameras.size(); ++v) {
      if (gInterrupted.load()) break;
      const std::string& cam = dataset.cameras[v];
      if (truth) {
        for (auto& pc : simulateViewCandidatesByPerson(*truth, fs.index, cam, simulated))
          for (auto& c : pc.candidates) {
            candidates[v].push_back(std::move(c));
            owner[v].push_back(pc.person);
          }
      } else {
        candidates[v] = pbd->detect(loadDatasetImage(dataset, fs, cam), detect);
      }
    }
    if (gInterrupted.load()) break;
    FrameSetFusionRecord record;
    record.frameset = fs.index;
    const auto fused = fuseFrameSet(dataset.rig, candidates, fusion);
    for (std::size_t p = 0; p < fused.size(); ++p) {
      FusedPersonRecord r = makePersonRecord(static_cast<int>(p), fused[p]);
      for (std::size_t v = 0; v < owner.size(); ++v) {
        const int c = fused[p].pose.chosen[v].index;
        if (c >= 0 && c < static_cast<int>(owner[v].size())) r.sourcePerson[v] = owner[v][c];
      }
      record.people.push_back(std::move(r));
    }
    people += record.people.size();
    results.framesets.push_back(std::move(record));
    saveFusionResults(results, o.output);
  }
  if (gInterrupted.load()) {
    if (!o.quiet) std::cerr << "\n";
    std::cerr << "mvreid: interrupted after " << results.framesets.size() << " of " << selected.size()
              << " frame-sets; " << o.output << " holds them (\"complete\": false)\n";
    throw Cancelled();
  }
  progress(selected.size(), selected.size(), "done");
  results.complete = true;
  saveFusionResults(results, o.output);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  emitJson({{"output", o.output},
            {"detector", results.detector},
            {"method", o.method},
            {"framesets", results.framesets.size()},
            {"people", people},
            {"seconds", seconds}},
           "-");
}

void setupFuse(CLI::App& app) {
  auto o = std::make_shared<FuseOptions>();
  CLI::App* cmd = app.add_subcommand("fuse", "Fuse 2D pose candidates of every view into 3D people (§2.3)");
  cmd->add_option("--dataset,-d", o->dataset, "Dataset folder")->required();
  cmd->add_option("--method,-m", o->method, "best | centroid | mre")->capture_default_str();
  cmd->add_option("--k", o->k, "Candidates per person and view")->capture_default_str();
  cmd->add_flag("--flip", o->flip, "Also try every candidate with left and right exchanged");
  cmd->add_flag("--robust", o->robust, "Drop a view whose error dominates (3 or more views)");
  cmd->add_option("--detector", o->detector, "pbd | simulated")->capture_default_str();
  cmd->add_option("--model", o->model, "Parts model (.mat) for --detector pbd");
  cmd->add_option("--candidates", o->candidates, "pbd: candidates kept per view before grouping")->capture_default_str();
  cmd->add_option("--noise", o->noise, "simulated: pixel noise (standard deviation)")->capture_default_str();
  cmd->add_option("--swap", o->swap, "simulated: left/right swap probability")->capture_default_str();
  cmd->add_option("--outlier", o->outlier, "simulated: outlier probability per joint")->capture_default_str();
  cmd->add_option("--seed", o->seed, "simulated: random seed")->capture_default_str();
  cmd->add_option("--framesets", o->framesets, "Frame-set indices, e.g. 0-4,7 (default all)");
  cmd->add_option("--output,-o", o->output, "Results file (JSON)")->required();
  cmd->add_flag("--quiet,-q", o->quiet, "No progress bar on stderr");
  cmd->callback([o] { runFuse(*o); });
}

}  // namespace
MVREID_CLI_COMMAND(setupFuse);
}  // namespace mvreid::cli
