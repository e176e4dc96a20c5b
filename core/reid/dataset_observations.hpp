#pragma once
// Person observations of a dataset for re-identification: per frame-set and identity, the
// views with their 2D joints, taken from the ground-truth annotations (joints marked visible)
// or from another source of per-view skeletons (e.g. fused and reprojected results).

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

// The reprojected skeletons of fused results (§2.3), one per view, of the fused people with an
// identity (fusion/fused_person_identity.hpp: by position against `annotations`, which may be
// null, else as the results record it). People left without identity are counted in
// `unidentified` and skipped. (person_sampling.hpp builds observations from the same results
// with the 3D skeletons: body-shaped patches, occlusion.)
ViewSkeletons skeletonsFromFusionResults(const FusionResults& results, const Annotations* annotations,
                                         int* unidentified = nullptr);

// One observation per (frame-set, person) with at least one view; images are decoded once
// per frame-set and camera. Views are in dataset camera order; PersonView::camera is the
// camera's index in Dataset::cameras. Skeletons of unidentified people are ignored.
std::vector<PersonObservation> observationsFromSkeletons(const Dataset& dataset, const ViewSkeletons& skeletons);

// The same with images from elsewhere (e.g. a scene generated in memory).
using ImageSource = std::function<cv::Mat(const FrameSet& frameset, const std::string& camera)>;
std::vector<PersonObservation> observationsFromSkeletons(const Dataset& dataset, const ViewSkeletons& skeletons,
                                                         const ImageSource& images);

}  // namespace mvreid
