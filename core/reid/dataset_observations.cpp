#include "reid/dataset_observations.hpp"

#include <algorithm>

#include "util/error.hpp"

namespace mvreid {

ViewSkeletons skeletonsFromAnnotations(const Annotations& annotations) {
  ViewSkeletons out;
  for (const PersonAnnotation& a : annotations.items) {
    if (a.person.empty()) continue;
    Skeleton2D s;
    for (int j = 0; j < kJointCount; ++j) {
      s.joints[j] = Eigen::Vector2d(a.joints[j].x, a.joints[j].y);
      s.valid[j] = a.joints[j].visibility == Visibility::Visible;
    }
    out[{a.frameset, a.camera, a.person}] = s;
  }
  return out;
}

std::vector<PersonObservation> observationsFromSkeletons(const Dataset& dataset, const ViewSkeletons& skeletons) {
  return observationsFromSkeletons(dataset, skeletons, [&dataset](const FrameSet& fs, const std::string& camera) {
    return loadDatasetImage(dataset, fs, camera);
  });
}

std::vector<PersonObservation> observationsFromSkeletons(const Dataset& dataset, const ViewSkeletons& skeletons,
                                                         const ImageSource& source) {
  std::map<std::pair<int, std::string>, PersonObservation> grouped;
  std::map<std::pair<int, std::string>, cv::Mat> images;
  for (const auto& [key, skeleton] : skeletons) {
    const auto& [frameset, camera, person] = key;
    if (person.empty()) continue;
    const FrameSet* fs = dataset.findFrameSet(frameset);
    if (!fs) throw Error("", "frame-set " + std::to_string(frameset), "frameset", "not in the dataset");
    const auto cam = dataset.cameraIndex(camera);
    if (!cam) throw Error("", "camera \"" + camera + "\"", "camera", "not in the dataset");
    if (!fs->images.count(camera)) continue;
    cv::Mat& image = images[{frameset, camera}];
    if (image.empty()) image = source(*fs, camera);
    if (image.empty()) continue;
    PersonObservation& o = grouped[{frameset, person}];
    o.frameset = frameset;
    o.person = person;
    o.views.push_back({static_cast<int>(*cam), image, skeleton, std::nullopt});
  }
  std::vector<PersonObservation> out;
  for (auto& [key, o] : grouped) {
    std::sort(o.views.begin(), o.views.end(), [](const PersonView& a, const PersonView& b) { return a.camera < b.camera; });
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace mvreid
