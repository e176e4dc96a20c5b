#pragma once
// One fusion run over the frame-sets of a dataset, shared by `mvreid fuse` and the studio's
// fusion panel: per frame-set, 2D candidates per view (detectFrameSet: the parts-based detector,
// the simulated one or imported detections), grouped into people, associated across views and
// fused (§2.3). With an output
// path the results file is rewritten atomically as frame-sets finish (FusionResultsWriter: after
// each one, unless writing would take more than a tenth of the run), so a killed run leaves a
// valid partial file ("complete": false) and a cancelled one a file of every finished frame-set.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "facing/frameset_facing.hpp"
#include "fusion/fusion_result.hpp"
#include "fusion/person_association.hpp"
#include "pipeline/frameset_detection.hpp"
#include "pipeline/fusion_run_options.hpp"
#include "pipeline/work_sharing.hpp"
#include "tracking/tracking_options.hpp"
#include "util/progress.hpp"

namespace mvreid {

struct FusionRun {
  FusionResults results;      // the finished frame-sets; complete unless cancelled
  std::size_t selected = 0;   // frame-sets the run was asked for
  bool cancelled = false;     // stopped through progress.cancel
  std::size_t people() const;
};

// Grouping for detectors that report each person once per view (imported detections): every
// detection is a hypothesis of its own, so two people side by side are never merged.
GroupingOptions separateDetectionsGrouping();

// The people of one frame-set from its detections: grouped, associated, fused, each with the
// person its chosen candidates came from where the detector knows it. Throws Cancelled when
// `fusion.fusion.cancel` is set during a long search.
// With `facing`, each person's facing is decided from the views (up: the world's, else each
// person's own) and mirrored people are put right.
FrameSetFusionRecord fuseDetectedFrameSet(const Dataset& dataset, const FrameSet& frameset,
                                          const FrameSetDetections& detections, const FrameSetFusionOptions& fusion,
                                          const FrameSetFacing* facing = nullptr,
                                          const std::optional<Eigen::Vector3d>& up = std::nullopt);

// The run of `mvreid fuse` and the studio, over the frame-sets shared by `sharing` (one loop for
// a process of its own, LocalWorkSharing, and for the ranks of an MPI job): each frame-set
// detected and fused by the rank it is handed to, the floor pass's second fusion by the rank
// that holds its detections; the floor, tracking and the results file on rank 0, which gathers
// the frame-sets in order and writes the file (plus "ranks" when shared). The other ranks return
// a run without results; a rank's failure is an Error on rank 0 naming the rank and the
// frame-set.
//
// Reports (0, selected, "frame-set N") before the first frame-set, (done, selected, "frame-set
// N") as each finishes and (selected, selected, "done") at the end; checks progress.cancel
// before every view and before every frame-set (cancelled in the floor pass, the file keeps the
// first fusion of the frame-sets not yet redone). Bad options or input (checkFusionRunOptions,
// unknown frame-sets, a missing model) throw Error before anything is written. With tracking the
// finished run's people are tracked (trackPeople) before the last save; a cancelled run's file
// has no tracks. The simulated detector takes the ground truth from `truth`, or from the
// dataset's annotations file when it is null. `onFrameSet` sees each finished frame-set on rank
// 0, in order (after it is saved; with the floor pass, once, in its second fusion).
FusionRun fuseDataset(const Dataset& dataset, const FusionRunOptions& options, WorkSharing& sharing,
                      const Progress& progress, const Annotations* truth = nullptr,
                      const std::function<void(const FrameSetFusionRecord&)>& onFrameSet = {});

// The same run in this process alone.
FusionRun fuseDataset(const Dataset& dataset, const FusionRunOptions& options, const Progress& progress = {},
                      const Annotations* truth = nullptr,
                      const std::function<void(const FrameSetFusionRecord&)>& onFrameSet = {});

}  // namespace mvreid
