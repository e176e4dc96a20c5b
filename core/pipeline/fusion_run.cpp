#include "pipeline/fusion_run.hpp"

#include <cmath>
#include <cstring>
#include <map>
#include <optional>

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
      throw Error((dataset.folder / kDatasetFileName).string(), "frame-set " + std::to_string(index), "framesets",
                  "no such frame-set in the dataset");
    selected.push_back(f);
  }
  return selected;
}

}  // namespace

GroupingOptions separateDetectionsGrouping() {
  GroupingOptions g;
  g.minOverlap = 2.0;          // no overlap reaches it
  g.maxAnchorDistance = 0.0;   // no distance is below it
  return g;
}

FrameSetFusionRecord fuseDetectedFrameSet(const Dataset& dataset, const FrameSet& frameset,
                                          const FrameSetDetections& detections, const FrameSetFusionOptions& fusion,
                                          const FrameSetFacing* facing, const std::optional<Eigen::Vector3d>& up) {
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
  if (facing) facing->decide(record, dataset, frameset, detections.views, up);
  return record;
}

std::size_t FusionRun::people() const {
  std::size_t n = 0;
  for (const auto& f : results.framesets) n += f.people.size();
  return n;
}

namespace {

// The checks of a run on its dataset, before anything is detected; the selected frame-sets.
std::vector<const FrameSet*> checkedFrameSets(const Dataset& dataset, const FusionRunOptions& options) {
  checkFusionRunOptions(options);
  if (options.association.minViews > static_cast<int>(dataset.cameras.size()))
    throw Error(dataset.folder.string(), "", "min_views",
                "expected at most " + std::to_string(dataset.cameras.size()) + " views (the dataset's cameras) but got " +
                    std::to_string(options.association.minViews));
  std::vector<const FrameSet*> selected = selectFrameSets(dataset, options.framesets);
  std::vector<double> times;
  for (const FrameSet* f : selected) times.push_back(f->timestamp);
  checkTrackingRate(options.tracking, 1.0 / medianFramePeriod(std::move(times)));  // before a long run, not after
  return selected;
}

// The results of a run before its first frame-set.
FusionResults emptyResults(const Dataset& dataset, const FusionRunOptions& options, const FrameSetDetector& detector) {
  FusionResults results;
  results.detector = detector.name();
  results.detectorOptions = detector.options();
  results.dataset = fusionDatasetLabel(dataset);
  results.options = options.fusion;
  results.floorPass = options.floorPass;
  results.up = options.up;
  results.minViews = options.association.minViews;
  results.hiddenPairs = options.association.hiddenPairs;
  results.recordedOptions = fusionRunOptionSet().recorded(options);
  results.cameras = dataset.cameras;
  results.complete = false;
  return results;
}

// The facing of a run's frame-sets, and its record in the results.
FrameSetFacing runFacing(const FusionRunOptions& options, FusionResults& results) {
  FrameSetFacing facing(options.facing);
  FacingOptions applied = options.facing;
  applied.motion = applied.motion && options.tracking.enabled;  // motion needs tracks
  if (applied.any()) results.facing = facingOptionsToJson(applied, facing.unavailable());
  return facing;
}

// The fusion options of the frame-sets of a run (cancel, the grouping of imported detections).
FrameSetFusionOptions frameSetFusionOptions(const FusionRunOptions& options, const Progress& progress) {
  FrameSetFusionOptions fusion = options.frameSetFusion();
  fusion.fusion.cancel = progress.cancel;  // large MRE searches take seconds per person
  if (options.detector == FusionDetector::Imported) fusion.grouping = separateDetectionsGrouping();
  return fusion;
}

// How the floor of a run is fitted to its people: level along the world's up when it is known.
FloorOptions runFloorOptions(const FusionRunOptions& options) {
  FloorOptions floor;
  floor.level = options.up.has_value();
  return floor;
}

// The end of a run whose frame-sets are all fused: tracking, then the floor under every person,
// and the complete file.
void completeRun(FusionResults& results, const Dataset& dataset, const FusionRunOptions& options,
                 std::optional<FusionResultsWriter>& writer) {
  trackPeople(results, dataset.rig, options.tracking, options.facing);
  results.complete = true;
  results.floor = estimateFloorPlane(results.skeletons(), options.up, runFloorOptions(options));
  if (writer) {
    if (options.tracking.enabled) writer->changedAll();  // tracks and filled gaps in every frame-set
    writer->save(results, true);
  }
}

// A frame-set's record between ranks: in the results file's own format (doubles written so
// that they read back the same), inside a results document of the run.
std::string recordBytes(const FusionResults& header, FrameSetFusionRecord record) {
  FusionResults one = header;
  one.framesets.push_back(std::move(record));
  return dumpJson(fusionResultsToJson(one), -1);
}

FrameSetFusionRecord recordFromBytes(const std::string& bytes) {
  FusionResults one = fusionResultsFromJson(Json::parse(bytes), "a frame-set from another rank");
  if (one.framesets.size() != 1) throw Error("", "a frame-set from another rank", "framesets", "expected one");
  return std::move(one.framesets.front());
}

std::string floorBytes(const std::optional<FloorPlane>& floor) {
  if (!floor) return {};
  const double values[5] = {floor->normal.x(), floor->normal.y(), floor->normal.z(), floor->offset,
                            static_cast<double>(floor->support)};
  return std::string(reinterpret_cast<const char*>(values), sizeof values);
}

std::optional<FloorPlane> floorFromBytes(const std::string& bytes) {
  if (bytes.empty()) return std::nullopt;
  double values[5];
  if (bytes.size() != sizeof values) throw Error("", "the floor from rank 0", "", "expected 5 numbers");
  std::memcpy(values, bytes.data(), sizeof values);
  FloorPlane floor;
  floor.normal = Eigen::Vector3d(values[0], values[1], values[2]);
  floor.offset = values[3];
  floor.support = static_cast<int>(values[4]);
  return floor;
}

}  // namespace

FusionRun fuseDataset(const Dataset& dataset, const FusionRunOptions& options, const Progress& progress,
                      const Annotations* truth, const std::function<void(const FrameSetFusionRecord&)>& onFrameSet) {
  LocalWorkSharing here;
  return fuseDataset(dataset, options, here, progress, truth, onFrameSet);
}

FusionRun fuseDataset(const Dataset& dataset, const FusionRunOptions& options, WorkSharing& sharing,
                      const Progress& progress, const Annotations* truth,
                      const std::function<void(const FrameSetFusionRecord&)>& onFrameSet) {
  FusionRun run;
  const std::vector<const FrameSet*> selected = checkedFrameSets(dataset, options);
  const std::size_t n = selected.size();
  run.selected = n;
  const FrameSetDetector detector(dataset, options.detectorSpec(), truth);
  FusionResults& results = run.results;
  results = emptyResults(dataset, options, detector);
  const FrameSetFacing facing = runFacing(options, results);
  if (sharing.ranks() > 1) results.ranks = sharing.ranks();
  const FusionResults header = results;
  const bool root = sharing.rank() == 0;
  std::optional<FusionResultsWriter> writer;
  if (root && !options.output.empty()) writer.emplace(options.output);
  if (writer) writer->save(results, true);  // a valid (empty) file from the start

  Progress cancelOnly;  // the work's: progress is drawn by rank 0 as results arrive
  cancelOnly.cancel = progress.cancel;
  FrameSetFusionOptions fusion = frameSetFusionOptions(options, progress);
  const bool floorPass = options.floorPass && !fusion.floor;
  const auto name = [&](std::size_t i) { return "frame-set " + std::to_string(selected[i]->index); };

  // A frame-set's record crosses between processes as bytes; one that stays in this process is
  // handed over as it is.
  const bool alone = sharing.ranks() <= 1;
  std::vector<std::optional<FrameSetFusionRecord>> handed(alone ? n : 0);
  const auto send = [&](std::size_t i, FrameSetFusionRecord&& record) -> std::string {
    if (!alone) return recordBytes(header, std::move(record));
    handed[i] = std::move(record);
    return {};
  };
  const auto receive = [&](std::size_t i, std::string&& bytes) -> FrameSetFusionRecord {
    if (!alone) return recordFromBytes(bytes);
    FrameSetFusionRecord record = std::move(*handed[i]);
    handed[i].reset();
    return record;
  };

  // First (or only) fusion: frame-sets handed out as ranks ask; rank 0 keeps them in order and
  // rewrites the file whenever the frame-sets finished from the first on grow, so the file
  // always holds what a single process would have written by then.
  std::map<std::size_t, FrameSetDetections> kept;  // this rank's frame-sets, for the floor pass
  std::vector<std::optional<FrameSetFusionRecord>> arrived(n);
  std::size_t inOrder = 0, count = 0;
  const auto firstFusion = [&](std::size_t i) {
    FrameSetDetections detections = detectFrameSet(dataset, *selected[i], detector, cancelOnly);
    cancelOnly.throwIfCancelled();
    FrameSetFusionRecord record = fuseDetectedFrameSet(dataset, *selected[i], detections, fusion,
                                                        floorPass ? nullptr : &facing, options.up);
    if (floorPass) kept[i] = std::move(detections);
    return send(i, std::move(record));
  };
  const auto firstArrived = [&](std::size_t i, std::string&& bytes) {
    arrived[i] = receive(i, std::move(bytes));
    if (++count < n) progress(count, n, name(count));
    const std::size_t before = inOrder;
    for (; inOrder < n && arrived[inOrder]; ++inOrder) {
      results.framesets.push_back(std::move(*arrived[inOrder]));
      arrived[inOrder].reset();
    }
    if (writer && inOrder > before) writer->save(results);
    if (!floorPass && onFrameSet)
      for (std::size_t j = before; j < inOrder; ++j) onFrameSet(results.framesets[j]);
  };
  // Cancelled: the file keeps the frame-sets finished in order (and, in the floor pass, the first
  // fusion of those not yet fused again), saved now if a save was skipped while the run was fast.
  const auto cancelled = [&] {
    run.cancelled = true;
    if (writer && writer->pending()) writer->save(run.results, true);
    return std::move(run);
  };
  if (root) progress(0, n, n ? name(0) : std::string());
  std::optional<std::vector<int>> owners;
  try {
    owners = sharing.share(n, firstFusion, firstArrived, name, progress.cancel);
  } catch (const Cancelled&) {
    return cancelled();
  }
  if (!owners) return cancelled();
  if (floorPass) {
    // The floor from every frame-set's people where they are gathered; each frame-set fused
    // again by the rank that holds its detections.
    std::string floor;
    if (root) floor = floorBytes(estimateFloorPlane(results.skeletons(), options.up, runFloorOptions(options)));
    fusion.floor = floorFromBytes(sharing.broadcast(floor));
    const auto secondFusion = [&](std::size_t i) {
      const auto it = kept.find(i);
      if (it == kept.end()) throw Error("", name(i), "", "its detections are not on this rank");
      return send(i, fuseDetectedFrameSet(dataset, *selected[i], it->second, fusion, &facing, options.up));
    };
    const auto secondArrived = [&](std::size_t i, std::string&& bytes) {
      results.framesets[i] = receive(i, std::move(bytes));
      if (writer) {
        writer->changed(i);
        writer->save(results);
      }
      if (onFrameSet) onFrameSet(results.framesets[i]);
    };
    try {
      if (!sharing.share(n, secondFusion, secondArrived, name, progress.cancel, *owners)) return cancelled();
    } catch (const Cancelled&) {
      return cancelled();
    }
  }
  if (!root) return run;
  progress(n, n, "done");
  completeRun(results, dataset, options, writer);
  return run;
}

}  // namespace mvreid
