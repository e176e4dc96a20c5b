#include "pipeline/fusion_run.hpp"

#include <cmath>

#include "fusion/floor_plane.hpp"
#include "fusion/fusion_result_io.hpp"
#include "tracking/people_tracking.hpp"
#include "util/error.hpp"
#include "util/limits.hpp"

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

DetectorSpec FusionRunOptions::detectorSpec() const {
  DetectorSpec spec = *this;
  spec.simulated.k = fusion.fusion.k;
  return spec;
}

void checkFusionRunOptions(const FusionRunOptions& options) {
  if (options.fusion.fusion.k < 1) throw Error("", "", "--k", "expected at least 1 candidate per view");
  if (options.fusion.fusion.k > kMaxFusionCandidates)
    throw Error("", "", "--k", "expected at most " + std::to_string(kMaxFusionCandidates) + " candidates per view but got " +
                                   std::to_string(options.fusion.fusion.k));
  const int minViews = options.fusion.association.minViews;
  if (minViews < 0 || minViews == 1)
    throw Error("", "", "--min-views", "expected 0 (automatic) or at least 2 views but got " + std::to_string(minViews));
  if (options.up && !(std::abs(options.up->norm() - 1.0) < 1e-6))
    throw Error("", "", "--up", "expected a unit direction (the world's up axis)");
  if (!(options.fusion.legTolerance > 0.0) || !std::isfinite(options.fusion.legTolerance))
    throw Error("", "", "leg tolerance", "expected a positive fraction of the person's height");
  checkDetectorSpec(options.detectorSpec());
  checkTrackingOptions(options.tracking);
}

GroupingOptions separateDetectionsGrouping() {
  GroupingOptions g;
  g.minOverlap = 2.0;          // no overlap reaches it
  g.maxAnchorDistance = 0.0;   // no distance is below it
  return g;
}

FrameSetFusionRecord fuseDetectedFrameSet(const Dataset& dataset, const FrameSet& frameset,
                                          const FrameSetDetections& detections, const FrameSetFusionOptions& fusion) {
  FrameSetFusionRecord record;
  record.frameset = frameset.index;
  record.timestamp = frameset.timestamp;
  const std::vector<FusedPerson> fused = fuseFrameSet(dataset.rig, detections.views, fusion);
  for (std::size_t p = 0; p < fused.size(); ++p) {
    FusedPersonRecord r = makePersonRecord(static_cast<int>(p), fused[p]);
    for (std::size_t v = 0; v < detections.owner.size(); ++v) {
      const int c = fused[p].pose.chosen[v].index;
      if (c >= 0 && c < static_cast<int>(detections.owner[v].size())) r.sourcePerson[v] = detections.owner[v][c];
    }
    record.people.push_back(std::move(r));
  }
  return record;
}

std::size_t FusionRun::people() const {
  std::size_t n = 0;
  for (const auto& f : results.framesets) n += f.people.size();
  return n;
}

FusionRun fuseDataset(const Dataset& dataset, const FusionRunOptions& options, const Progress& progress,
                      const Annotations* truth, const std::function<void(const FrameSetFusionRecord&)>& onFrameSet) {
  checkFusionRunOptions(options);
  if (options.fusion.association.minViews > static_cast<int>(dataset.cameras.size()))
    throw Error(dataset.folder.string(), "", "--min-views",
                "expected at most " + std::to_string(dataset.cameras.size()) + " views (the dataset's cameras) but got " +
                    std::to_string(options.fusion.association.minViews));
  FusionRun run;
  const std::vector<const FrameSet*> selected = selectFrameSets(dataset, options.framesets);
  run.selected = selected.size();
  {
    std::vector<double> times;
    for (const FrameSet* f : selected) times.push_back(f->timestamp);
    checkTrackingRate(options.tracking, 1.0 / medianFramePeriod(std::move(times)));  // before a long run, not after
  }

  const FrameSetDetector detector(dataset, options.detectorSpec(), truth);
  FusionResults& results = run.results;
  results.detector = detector.name();
  results.detectorOptions = detector.options();
  results.dataset = dataset.name.empty() ? dataset.folder.filename().string() : dataset.name;
  if (dataset.isSynthetic()) results.dataset += " (" + dataset.synthetic + ")";
  results.options = options.fusion.fusion;
  results.floorPass = options.floorPass;
  results.up = options.up;
  results.minViews = options.fusion.association.minViews;
  results.cameras = dataset.cameras;
  results.complete = false;
  const bool save = !options.output.empty();
  if (save) saveFusionResults(results, options.output);  // a valid (empty) file from the start

  FrameSetFusionOptions fusion = options.fusion;
  fusion.fusion.cancel = progress.cancel;  // large MRE searches take seconds per person
  if (options.detector == FusionDetector::Imported) fusion.grouping = separateDetectionsGrouping();
  const bool floorPass = options.floorPass && !fusion.floor;
  FloorOptions floorOptions;
  floorOptions.level = options.up.has_value();
  std::vector<FrameSetDetections> kept;  // for the floor pass's second fusion
  for (std::size_t i = 0; i < selected.size(); ++i) {
    const FrameSet& fs = *selected[i];
    progress(i, selected.size(), "frame-set " + std::to_string(fs.index));
    FrameSetDetections detections = detectFrameSet(dataset, fs, detector, progress);
    if (progress.cancelled()) {
      run.cancelled = true;
      return run;
    }
    try {
      results.framesets.push_back(fuseDetectedFrameSet(dataset, fs, detections, fusion));
    } catch (const Cancelled&) {
      run.cancelled = true;
      return run;
    }
    if (save) saveFusionResults(results, options.output);
    if (floorPass)
      kept.push_back(std::move(detections));
    else if (onFrameSet)
      onFrameSet(results.framesets.back());
  }
  if (floorPass) {
    fusion.floor = estimateFloorPlane(results.skeletons(), options.up, floorOptions);
    for (std::size_t i = 0; i < selected.size(); ++i) {
      if (progress.cancelled()) {
        run.cancelled = true;
        return run;
      }
      try {
        results.framesets[i] = fuseDetectedFrameSet(dataset, *selected[i], kept[i], fusion);
      } catch (const Cancelled&) {
        run.cancelled = true;
        return run;
      }
      if (save) saveFusionResults(results, options.output);
      if (onFrameSet) onFrameSet(results.framesets[i]);
    }
  }
  progress(selected.size(), selected.size(), "done");
  trackPeople(results, dataset.rig, options.tracking);
  results.complete = true;
  results.floor = estimateFloorPlane(results.skeletons(), options.up, floorOptions);
  if (save) saveFusionResults(results, options.output);
  return run;
}

}  // namespace mvreid
