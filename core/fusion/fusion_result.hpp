#pragma once
// The outcome of a fusion run: per frame-set the people found, each with its 3D skeleton, the
// 2D skeletons per view (observed, reprojected, the view's best detection), per-joint and
// per-view reprojection errors, the chosen candidates; the method, options and detector used;
// and the floor under the people. Its file format is in fusion_result_io.hpp.

#include <optional>
#include <string>
#include <vector>

#include "dataset/dataset.hpp"
#include "fusion/floor_plane.hpp"
#include "fusion/person_association.hpp"
#include "util/json_file.hpp"

namespace mvreid {

struct FusedPersonRecord {
  int person = 0;                                   // index within the frame-set
  FusedPose pose;
  std::vector<std::optional<Skeleton2D>> bestDetection;  // per view: the hypothesis' top candidate
  std::vector<std::string> sourcePerson;            // per view: who the detections belong to, if known
  double associationErrorFraction = 0.0;
};

struct FrameSetFusionRecord {
  int frameset = 0;
  // The dataset frame-set's timestamp (seconds), so results cannot be read against another
  // recording; files written before it was recorded have none.
  std::optional<double> timestamp;
  std::vector<FusedPersonRecord> people;
};

struct FusionResults {
  std::string dataset;
  std::string detector;                 // "simulated" for the simulated detector
  Json detectorOptions = Json::object();
  FusionOptions options;
  std::vector<std::string> cameras;     // view order of every per-view array
  bool complete = false;                // false while (or if interrupted while) running
  std::vector<FrameSetFusionRecord> framesets;
  // Under every fused person of the run (up taken from the people), once the run completes.
  std::optional<FloorPlane> floor;

  const FrameSetFusionRecord* find(int frameset) const;
  std::vector<Skeleton3D> skeletons() const;  // every fused person's, in frame-set order
};

// A record from fuseFrameSet's output (best detection = each hypothesis' seed).
FusedPersonRecord makePersonRecord(int index, const FusedPerson& person);

// Throws Error naming `file` when `results` cannot be of `dataset`: a camera the dataset does
// not have, a frame-set it does not have, or a frame-set recorded at another time.
void checkFusionResultsMatchDataset(const FusionResults& results, const Dataset& dataset, const std::string& file);

}  // namespace mvreid
