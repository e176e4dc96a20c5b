#pragma once
// What a calibration is refined or found from: the joints of the people in the scene, each a 3D
// point seen in several views. A joint track is one joint of one person in one frame-set with
// its 2D observations (distorted pixels, with the detector's confidence as weight), taken from a
// fusion run's people (the observations the fusion triangulated) or from annotations.

#include <string>
#include <vector>

#include "dataset/annotations.hpp"
#include "fusion/fusion_result.hpp"
#include "geometry/camera.hpp"
#include "geometry/triangulation.hpp"

namespace mvreid {

struct JointTrack {
  int frameset = 0;
  int person = 0;  // index within the frame-set (results) or in the annotations' person order
  int joint = 0;
  std::vector<Observation> views;  // camera = index into the rig; at least two
};

// The observations each fused person's joints were triangulated from (FusedPose::triangulates),
// of the frame-sets in `framesets` (empty = all), people filled in by tracking left out. Views
// are matched to `rig` by camera id; Error naming `file` for a camera the rig lacks.
std::vector<JointTrack> jointTracksFromResults(const FusionResults& results, const Rig& rig,
                                               const std::vector<int>& framesets = {}, const std::string& file = {});

// The annotated joints (visible or occluded, each weight 1) of every person in two views or more.
std::vector<JointTrack> jointTracksFromAnnotations(const Annotations& annotations, const Rig& rig,
                                                   const std::vector<int>& framesets = {});

// The people's heights, one per (frame-set, person) whose joints `rig` triangulates: the top of
// the head to the ankles along the body (head-neck, neck to the middle of the hips, then
// hip-knee-ankle averaged over the legs seen; the soles are not among the 14 joints). People
// without a head, a neck, both hips and one leg's knee and ankle are left out.
std::vector<double> peopleHeights(const Rig& rig, const std::vector<JointTrack>& tracks);
// One bone's lengths (an index into skeletonBones()), one per person that has both its joints.
std::vector<double> boneLengths(const Rig& rig, const std::vector<JointTrack>& tracks, int bone);

// Observations per rig camera.
std::vector<int> observationsPerCamera(const std::vector<JointTrack>& tracks, std::size_t cameras);

}  // namespace mvreid
