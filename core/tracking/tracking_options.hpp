#pragma once
// The options of following people over the frame-sets of a fusion run (core/tracking): how fused
// people are associated into tracks, how long a track may go unseen, how each joint's track is
// filtered in time and whether the track's bone lengths are enforced in its fusion. One struct
// for `mvreid fuse` and the studio, with its defaults and the check of its fields.

#include <string>
#include <string_view>

#include "options/option_set.hpp"
#include "tracking/one_euro_filter.hpp"
#include "util/json_file.hpp"

namespace mvreid {

enum class TemporalFilter { None, Butterworth, OneEuro };

// "none" | "butterworth" | "one-euro".
std::string_view temporalFilterName(TemporalFilter filter);
// Throws Error naming `field` for any other name.
TemporalFilter temporalFilterFromName(std::string_view name, const std::string& field = "filter");

struct TrackingOptions {
  bool enabled = false;
  // A fused person continues a track when its joints lie, in median, within gateMetres plus
  // maxSpeed times the time since the track was last seen of where the track is predicted
  // (its last skeleton moved on at its recent speed).
  double gateMetres = 0.5;
  double maxSpeed = 2.5;  // metres per second
  // Frame-sets a track may miss and still continue; joints (and whole people) missing for at
  // most this many frame-sets inside a track are filled in from the frame-sets around them.
  int maxGap = 10;

  TemporalFilter filter = TemporalFilter::None;
  // Butterworth: cut-off (below half the frame-set rate) and order of each pass; filtfilt runs it
  // forward and backward (zero lag, the order doubled). 6 Hz and 4 as in Pose2Sim.
  double cutoffHz = 6.0;
  int order = 4;
  OneEuroOptions oneEuro;  // causal, for live use

  // Per track the median length of every bone, then each frame-set's skeleton fused again with
  // those lengths as a soft prior: a bone boneToleranceMetres off its length costs as much as
  // an observation the track's median reprojection error off its detection.
  bool bonePrior = false;
  double boneToleranceMetres = 0.01;

  // Per track, left and right of each frame-set exchanged where that keeps the facings of
  // frame-sets within facingWindowSeconds of each other in agreement (facing_continuity.hpp): a
  // flip-aware fusion's left/right is a tie the views cannot break. Before the bone prior and
  // the filters. Off by default: people who turn more than 120 degrees within the window (the
  // synthetic demo's walk in circles, 0.5 s apart) are flipped wrongly.
  bool consistentFacing = false;
  double facingWindowSeconds = 1.0;

  bool operator==(const TrackingOptions&) const = default;
};

// Throws Error naming the field ("gate_m", "max_speed_mps", "max_gap", "cutoff_hz", "order",
// "min_cutoff_hz", "beta", "derivative_cutoff_hz", "bone_tolerance_m", "facing_window_s", or
// "filter"/"bone_prior"/"consistent_facing" when they are asked for without tracking). The cut-off's upper bound is checkTrackingRate's.
void checkTrackingOptions(const TrackingOptions& options);

// Throws Error naming "cutoff_hz" when a Butterworth filter's cut-off is not below half the
// frame-set rate `rateHz` (the sampling theorem's limit).
void checkTrackingRate(const TrackingOptions& options, double rateHz);

// The options above, declared once (for `mvreid fuse --track`, the studio's fusion panel, settings
// and results); every option but "track" applies with tracking only.
const OptionSet<TrackingOptions>& trackingOptionSet();

// As recorded in fusion results ("tracking"): the fields above by their names; null when
// tracking is off.
Json trackingOptionsToJson(const TrackingOptions& options);

}  // namespace mvreid
