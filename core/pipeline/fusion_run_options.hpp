#pragma once
// The options of a fusion run and their one declaration (fusionRunOptionSet): `mvreid fuse`'s
// flags, the studio's fusion panel, its saved settings, the options a results file records and a
// run's description all come from it.

#include <filesystem>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "facing/frameset_facing.hpp"
#include "fusion/fusion_result.hpp"
#include "fusion/person_association.hpp"
#include "options/option_set.hpp"
#include "pipeline/frameset_detection.hpp"
#include "tracking/tracking_options.hpp"

namespace mvreid {

// The detector's part of the options is a DetectorSpec (frameset_detection.hpp), the fusion of
// each frame-set's a FrameSetFusionOptions (fusion.k, association.minViews, ...); the simulated
// detector's k is the fusion's (fusion.k), whatever simulated.k says.
struct FusionRunOptions : DetectorSpec, FrameSetFusionOptions {
  TrackingOptions tracking;  // people followed over the frame-sets, once all are fused
  // Which way each fused person faces, from faces, face keypoints and (tracked) the direction of
  // travel; a person the evidence says is mirrored has left and right exchanged as a whole
  // before tracking (facing/frameset_facing.hpp). All cues by default: each applies where it can.
  FacingOptions facing;
  // Unless `floor` is given: the selected frame-sets are fused once without a floor, the floor
  // under their people is estimated (estimateFloorPlane, up from the people), and they are fused
  // again on it (legs checked against it, people who do not stand on it refused; see
  // FrameSetFusionOptions::floor). For real recordings, where legs land on the background.
  bool floorPass = false;
  // The world's up direction (unit), when the calibration's world is known to have one, e.g.
  // -y for CMU Panoptic, +z for Qualisys/Pose2Sim: the floor (of the results and of the floor
  // pass) is levelled along it. Unset: up is taken from the people (estimateUpDirection).
  std::optional<Eigen::Vector3d> up;
  std::vector<int> framesets;    // frame-set indices; empty = every frame-set
  std::filesystem::path output;  // results file; empty = nothing written

  // The detector as the run uses it (simulated.k = fusion.k).
  DetectorSpec detectorSpec() const;
  // The options of one frame-set's fusion.
  const FrameSetFusionOptions& frameSetFusion() const { return *this; }
};

// Every option of a fusion run, declared once. Mutable only so that a test can declare one more.
OptionSet<FusionRunOptions>& fusionRunOptionSet();

// The options a results file says its run had: its fields and its recorded options (the output,
// frame-sets and anything not recorded at their defaults).
FusionRunOptions fusionRunOptionsOf(const FusionResults& results);

// Throws Error naming the option for options no run can use: a value outside its declaration,
// an unknown choice, and the rules between options (checkDetectorSpec, checkTrackingOptions).
void checkFusionRunOptions(const FusionRunOptions& options);

}  // namespace mvreid
