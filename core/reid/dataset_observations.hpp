#pragma once
// Person observations of a dataset for re-identification: per frame-set and identity, the
// views with their 2D joints, taken from the ground-truth annotations (joints marked visible)
// or from another source of per-view skeletons. (A fusion run's people: person_sampling.hpp.)

#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "fusion/fusion_result.hpp"
#include "reid/person_observation.hpp"

namespace mvreid {

// Skeletons keyed by (frame-set index, camera id, person id).
using ViewSkeletons = std::map<std::tuple<int, std::string, std::string>, Skeleton2D>;

// Only joints annotated as visible (occluded joints would describe the occluder).
ViewSkeletons skeletonsFromAnnotations(const Annotations& annotations);

// One observation per (frame-set, person) with at least one view; images are decoded once
// per frame-set and camera. Views are in dataset camera order; PersonView::camera is the
// camera's index in Dataset::cameras. Skeletons of unidentified people are ignored.
std::vector<PersonObservation> observationsFromSkeletons(const Dataset& dataset, const ViewSkeletons& skeletons);

// The same with images from elsewhere (e.g. a scene generated in memory).
using ImageSource = std::function<cv::Mat(const FrameSet& frameset, const std::string& camera)>;
std::vector<PersonObservation> observationsFromSkeletons(const Dataset& dataset, const ViewSkeletons& skeletons,
                                                         const ImageSource& images);

}  // namespace mvreid
