#include "pipeline/fusion_run.hpp"

#include <cmath>
#include <memory>
#include <optional>

#include "fusion/fusion_result_io.hpp"
#include "pose/parts_detector.hpp"
#include "pose/parts_model.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

std::vector<const FrameSet*> selectFrameSets(const Dataset& dataset, const std::vector<int>& indices) {
  std::vector<const FrameSet*> selected;
  if (indices.empty()) {
    for (const auto& f : dataset.framesets) selected.push_back(&f);
    return selected;
  }
  for (int index : indices) {
    const FrameSet* f = dataset.findFrameSet(index);
    if (!f)
      throw Error((dataset.folder / kDatasetFileName).string(), "frame-set " + std::to_string(index), "--framesets",
                  "no such frame-set in the dataset");
    selected.push_back(f);
  }
  return selected;
}

}  // namespace

DetectOptions defaultFusionDetectOptions() {
  DetectOptions d;
  d.topK = 200;
  d.nms = false;
  return d;
}

FusionDetector fusionDetectorFromName(std::string_view name, const std::string& field) {
  if (name == "simulated") return FusionDetector::Simulated;
  if (name == "pbd") return FusionDetector::Pbd;
  throw Error("", "", field, "expected pbd or simulated but got \"" + std::string(name) + "\"");
}

void checkFusionRunOptions(const FusionRunOptions& options) {
  if (options.fusion.fusion.k < 1) throw Error("", "", "--k", "expected at least 1 candidate per view");
  if (options.detector == FusionDetector::Simulated) {
    checkSimulatedDetectorOptions(options.simulated);  // its k is the run's, checked above
    return;
  }
  if (options.model.empty()) throw Error("", "", "--model", "--detector pbd needs --model MODEL.mat");
  const DetectOptions& d = options.pbd;
  if (d.topK < 1) throw Error("", "", "--candidates", "expected at least 1 candidate per view");
  checkDetectOptions(d);
}

std::size_t FusionRun::people() const {
  std::size_t n = 0;
  for (const auto& f : results.framesets) n += f.people.size();
  return n;
}

FusionRun fuseDataset(const Dataset& dataset, const FusionRunOptions& options, const Progress& progress,
                      const Annotations* truth, const std::function<void(const FrameSetFusionRecord&)>& onFrameSet) {
  checkFusionRunOptions(options);
  const bool simulated = options.detector == FusionDetector::Simulated;

  FusionRun run;
  const std::vector<const FrameSet*> selected = selectFrameSets(dataset, options.framesets);
  run.selected = selected.size();

  std::optional<Annotations> loaded;
  SimulatedDetectorOptions simulation = options.simulated;
  std::unique_ptr<PartsDetector> pbd;
  DetectOptions detect;
  FusionResults& results = run.results;
  if (simulated) {
    if (!truth) {
      const auto path = dataset.folder / kAnnotationsFileName;
      if (!std::filesystem::exists(path))
        throw Error(path.string(), "", "", "the simulated detector needs the ground-truth annotations of the dataset");
      loaded = loadAnnotations(path);
      truth = &*loaded;
    }
    simulation.k = options.fusion.fusion.k;
    results.detector = kSimulatedDetectorName;
    results.detectorOptions = simulatedDetectorOptionsToJson(simulation);
  } else {
    pbd = std::make_unique<PartsDetector>(readPartsModel(options.model.string()));
    detect = options.pbd;
    results.detector = "pbd";
    results.detectorOptions = {{"model", options.model.filename().string()},
                               {"candidates", detect.topK},
                               {"threshold", detect.threshold},
                               {"target_width", detect.targetWidth},
                               {"target_height", detect.targetHeight},
                               {"nms", detect.nms ? Json(detect.nmsOverlap) : Json()}};
  }
  results.dataset = dataset.name.empty() ? dataset.folder.filename().string() : dataset.name;
  if (dataset.isSynthetic()) results.dataset += " (" + dataset.synthetic + ")";
  results.options = options.fusion.fusion;
  results.cameras = dataset.cameras;
  results.complete = false;
  const bool save = !options.output.empty();
  if (save) saveFusionResults(results, options.output);  // a valid (empty) file from the start

  FrameSetFusionOptions fusion = options.fusion;
  fusion.fusion.cancel = progress.cancel;  // large MRE searches take seconds per person
  for (std::size_t i = 0; i < selected.size(); ++i) {
    const FrameSet& fs = *selected[i];
    progress(i, selected.size(), "frame-set " + std::to_string(fs.index));
    // Per view the candidates and, for the simulated detector, the person each one came from.
    std::vector<ViewCandidates> candidates(dataset.cameras.size());
    std::vector<std::vector<std::string>> owner(dataset.cameras.size());
    for (std::size_t v = 0; v < dataset.cameras.size() && !progress.cancelled(); ++v) {
      const std::string& cam = dataset.cameras[v];
      if (simulated) {
        for (auto& pc : simulateViewCandidatesByPerson(*truth, fs.index, cam, simulation))
          for (auto& c : pc.candidates) {
            candidates[v].push_back(std::move(c));
            owner[v].push_back(pc.person);
          }
      } else {
        candidates[v] = pbd->detect(loadDatasetImage(dataset, fs, cam), detect);
      }
    }
    if (progress.cancelled()) {
      run.cancelled = true;
      return run;
    }
    FrameSetFusionRecord record;
    record.frameset = fs.index;
    record.timestamp = fs.timestamp;
    std::vector<FusedPerson> fused;
    try {
      fused = fuseFrameSet(dataset.rig, candidates, fusion);
    } catch (const Cancelled&) {
      run.cancelled = true;
      return run;
    }
    for (std::size_t p = 0; p < fused.size(); ++p) {
      FusedPersonRecord r = makePersonRecord(static_cast<int>(p), fused[p]);
      for (std::size_t v = 0; v < owner.size(); ++v) {
        const int c = fused[p].pose.chosen[v].index;
        if (c >= 0 && c < static_cast<int>(owner[v].size())) r.sourcePerson[v] = owner[v][c];
      }
      record.people.push_back(std::move(r));
    }
    results.framesets.push_back(std::move(record));
    if (save) saveFusionResults(results, options.output);
    if (onFrameSet) onFrameSet(results.framesets.back());
  }
  progress(selected.size(), selected.size(), "done");
  results.complete = true;
  results.floor = estimateFloorPlane(results.skeletons());
  if (save) saveFusionResults(results, options.output);
  return run;
}

}  // namespace mvreid
