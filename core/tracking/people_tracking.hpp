#pragma once
// Following the fused people of a run over its frame-sets (the method's future work: "adding time
// consistency constraint between subsequent detections"). In time order, fused people are
// associated into tracks (PersonTracker: gated 3D distance, optimal assignment, gaps of up to
// maxGap frame-sets). Then per track: its bone lengths (median over the track), each frame-set's
// skeleton fused again with them as a soft prior (bone_length_prior, when asked), joints and
// whole people missing for at most maxGap frame-sets filled in (gap_filling), every joint's
// trajectory filtered in time (Butterworth forward-backward, zero lag, or the causal One-Euro
// filter), and the skeletons reprojected and measured against the same observations again.

#include "facing/frameset_facing.hpp"
#include "fusion/fusion_result.hpp"
#include "geometry/camera.hpp"
#include "tracking/tracking_options.hpp"

namespace mvreid {

// Tracks `results` in place: every person gets a track id, filled people are added to the
// frame-sets of the gaps (person indices after the fused ones, "filled"), and results.tracks and
// results.tracking describe the tracks and the options. Filtering assumes evenly spaced
// frame-sets (the median interval of their timestamps is the sampling period). Throws Error
// before changing anything for options no run can use (checkTrackingOptions) and for a
// Butterworth cut-off at or above half the frame-set rate, naming "cutoff_hz". Does nothing when
// options.enabled is false.
void trackPeople(FusionResults& results, const Rig& rig, const TrackingOptions& options);
// The same with the run's facing cues: with `facing.motion`, once the people are associated, each
// person's direction of travel over its track (facing.motionWindowSeconds either side) is added to
// its facing evidence and the facing decided again (a person the evidence says is mirrored
// exchanges left and right), before consistent facing, the bone prior and the filters; with
// consistent facing, each person's evidence weighs in against its neighbours'.
void trackPeople(FusionResults& results, const Rig& rig, const TrackingOptions& options, const FacingOptions& facing);

// The median reprojection error (px) of the given people against their observations: every
// observed joint of every view with a measured error, as fusion reports it.
double medianReprojectionErrorPx(const std::vector<const FusedPose*>& poses);

}  // namespace mvreid
