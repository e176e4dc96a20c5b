#pragma once
// One fusion run over the frame-sets of a dataset, shared by `mvreid fuse` and the studio's
// fusion panel: per frame-set, 2D candidates per view from the parts-based detector or the
// simulated one, grouped into people, associated across views and fused (§2.3). With an output
// path the results file is rewritten atomically after every frame-set, so a cancelled run leaves
// a valid partial file ("complete": false).

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "dataset/simulated_detector.hpp"
#include "fusion/fusion_result.hpp"
#include "fusion/person_association.hpp"
#include "pose/parts_detector.hpp"
#include "util/progress.hpp"

namespace mvreid {

enum class FusionDetector { Simulated, Pbd };

// "simulated" | "pbd"; anything else is an Error naming `field`.
FusionDetector fusionDetectorFromName(std::string_view name, const std::string& field = "detector");

// pbd: detection per view for fusion. Many candidates without suppression, so grouping sees the
// candidates around each person; NMS (the original uses 0.1) keeps one per person instead.
DetectOptions defaultFusionDetectOptions();

struct FusionRunOptions {
  FrameSetFusionOptions fusion;        // method, k, flip-aware, robust; grouping, association
  FusionDetector detector = FusionDetector::Simulated;
  SimulatedDetectorOptions simulated;  // noise, swaps, outliers, seed; its k is fusion.fusion.k
  std::filesystem::path model;         // parts model (.mat) of the pbd detector
  DetectOptions pbd = defaultFusionDetectOptions();
  std::vector<int> framesets;          // frame-set indices; empty = every frame-set
  std::filesystem::path output;        // results file; empty = nothing written
};

struct FusionRun {
  FusionResults results;      // the finished frame-sets; complete unless cancelled
  std::size_t selected = 0;   // frame-sets the run was asked for
  bool cancelled = false;     // stopped through progress.cancel
  std::size_t people() const;
};

// Throws Error for options no run can use (k < 1, the pbd detector without a model, detection
// sizes, overlap or candidate counts out of range), naming the CLI option.
void checkFusionRunOptions(const FusionRunOptions& options);

// Reports (frame-sets done, selected, "frame-set N") before each frame-set and (selected,
// selected, "done") at the end; checks progress.cancel before every view. Bad options or input
// (checkFusionRunOptions, unknown frame-sets, a missing model) throw Error before anything is
// written. The simulated detector takes the ground truth from
// `truth`, or from the dataset's annotations file when it is null. `onFrameSet` sees each
// finished frame-set (after it is saved).
FusionRun fuseDataset(const Dataset& dataset, const FusionRunOptions& options, const Progress& progress = {},
                      const Annotations* truth = nullptr,
                      const std::function<void(const FrameSetFusionRecord&)>& onFrameSet = {});

}  // namespace mvreid
