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
#include "fusion/person_facing.hpp"
#include "util/json_file.hpp"

namespace mvreid {

struct FusedPersonRecord {
  int person = 0;                                   // index within the frame-set
  FusedPose pose;
  std::vector<std::optional<Skeleton2D>> bestDetection;  // per view: the hypothesis' top candidate
  std::vector<std::string> sourcePerson;            // per view: who the detections belong to, if known
  double associationErrorFraction = 0.0;
  // Tracking over frame-sets (core/tracking): the person's track, the joints filled in from the
  // track's neighbouring frame-sets, and whether the whole person is such a filling (a frame-set
  // of a gap in which fusion did not find the person: no observations).
  std::optional<int> track;
  PerJoint<bool> interpolated{};
  bool filled = false;
  // Which way the person faces and the evidence (core/facing), when the run decided it.
  std::optional<PersonFacing> facing;
};

struct FrameSetFusionRecord {
  int frameset = 0;
  // The dataset frame-set's timestamp (seconds), so results cannot be read against another
  // recording; files written before it was recorded have none.
  std::optional<double> timestamp;
  std::vector<FusedPersonRecord> people;
};

// One person followed over the frame-sets of a run, as tracking leaves it: where it starts and
// ends, its bone lengths (skeletonBones() order, NaN where unknown) and how much they vary
// (coefficient of variation over the track) and how far it reprojects from the observations
// (median px) as fused and once tracked (filtered, bone prior).
struct TrackRecord {
  int track = 0;
  int firstFrameset = 0, lastFrameset = 0;
  int framesets = 0;  // frame-sets with the person, fillings included
  int filled = 0;     // of them, fillings
  std::vector<double> boneLengths, boneCvFused, boneCvTracked;
  double reprojectionFusedPx = 0.0, reprojectionTrackedPx = 0.0;
};

struct FusionResults {
  std::string dataset;
  std::string detector;                 // "simulated" for the simulated detector
  Json detectorOptions = Json::object();
  FusionOptions options;
  // How the run fused beyond `options` (FusionRunOptions): twice, the second time on the floor;
  // the world's up axis it was given; the views a person needed (0: the rig's default); whether
  // people of two views hidden behind others could be taken (AssociationOptions::hiddenPairs).
  bool floorPass = false;
  std::optional<Eigen::Vector3d> up;
  int minViews = 0;
  bool hiddenPairs = true;
  // The processes that shared the run (the ranks of an MPI job; 1 for a process of its own).
  int ranks = 1;
  std::vector<std::string> cameras;     // view order of every per-view array
  bool complete = false;                // false while (or if interrupted while) running
  std::vector<FrameSetFusionRecord> framesets;
  // Under every fused person of the run (up taken from the people), once the run completes.
  std::optional<FloorPlane> floor;
  // Tracking's options (null when the run did not track) and its tracks.
  Json tracking = nullptr;
  // The facing cues and weights of the run (null when it decided no facing).
  Json facing = nullptr;
  std::vector<TrackRecord> tracks;
  // The run's options as their declarations record them (pipeline/fusion_run_options.hpp), by
  // results section ("fusion", "detector_options", "tracking"): the file holds every one of them,
  // the fields above where they have one. Read back as the file has them.
  Json recordedOptions = Json::object();

  const FrameSetFusionRecord* find(int frameset) const;
  // Seconds per frame-set: medianFramePeriod of the frame-sets' timestamps.
  double framePeriod() const;
  std::vector<Skeleton3D> skeletons() const;  // every fused person's, in frame-set order
};

// The median interval between consecutive distinct timestamps (in any order); 1 s without two.
double medianFramePeriod(std::vector<double> timestamps);

// A record from fuseFrameSet's output (best detection = each hypothesis' seed).
FusedPersonRecord makePersonRecord(int index, const FusedPerson& person);

// What results record as their dataset (FusionRun): its name (else its folder's), with the
// synthetic label.
std::string fusionDatasetLabel(const Dataset& dataset);

// Throws Error naming `file` when `results` cannot be of `dataset`: a camera the dataset does
// not have, a frame-set it does not have, or a frame-set recorded at another time.
void checkFusionResultsMatchDataset(const FusionResults& results, const Dataset& dataset, const std::string& file);

}  // namespace mvreid
