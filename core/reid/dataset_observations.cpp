#include "reid/dataset_observations.hpp"

#include <algorithm>

#include "features/joint_keypoints.hpp"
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

namespace {

// Nearest annotated person in the frame-set, or empty.
std::string nearestAnnotated(const Annotations& annotations, int frameset, const std::vector<std::string>& cameras,
                             const FusedPose& pose) {
  std::map<std::string, std::pair<double, int>> dist;  // person -> (sum of distances, count)
  std::map<std::string, double> height;
  for (std::size_t v = 0; v < cameras.size() && v < pose.reprojected.size(); ++v) {
    for (const PersonAnnotation* a : annotationsInView(annotations, frameset, cameras[v])) {
      if (a->person.empty()) continue;
      const Skeleton2D truth = a->skeleton();
      if (const auto h = skeletonScale(truth)) height[a->person] = std::max(height[a->person], *h);
      for (int j = 0; j < kJointCount; ++j) {
        if (!truth.valid[j] || !pose.reprojected[v].valid[j]) continue;
        auto& d = dist[a->person];
        d.first += (truth.joints[j] - pose.reprojected[v].joints[j]).norm();
        d.second += 1;
      }
    }
  }
  std::string best;
  double bestMean = 0;
  for (const auto& [person, d] : dist) {
    const double mean = d.first / d.second;
    if (mean < 0.25 * height[person] && (best.empty() || mean < bestMean)) best = person, bestMean = mean;
  }
  return best;
}

}  // namespace

ViewSkeletons skeletonsFromFusionResults(const FusionResults& results, const Annotations* annotations,
                                         int* unidentified) {
  ViewSkeletons out;
  int missing = 0;
  for (const FrameSetFusionRecord& fs : results.framesets) {
    for (const FusedPersonRecord& p : fs.people) {
      std::map<std::string, int> votes;
      for (const std::string& s : p.sourcePerson)
        if (!s.empty()) ++votes[s];
      std::string person;
      int most = 0;
      for (const auto& [name, n] : votes)
        if (n > most) person = name, most = n;
      if (person.empty() && annotations) person = nearestAnnotated(*annotations, fs.frameset, results.cameras, p.pose);
      if (person.empty()) {
        ++missing;
        continue;
      }
      for (std::size_t v = 0; v < results.cameras.size() && v < p.pose.reprojected.size(); ++v)
        out[{fs.frameset, results.cameras[v], person}] = p.pose.reprojected[v];
    }
  }
  if (unidentified) *unidentified = missing;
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
    o.views.push_back({static_cast<int>(*cam), image, skeleton});
  }
  std::vector<PersonObservation> out;
  for (auto& [key, o] : grouped) {
    std::sort(o.views.begin(), o.views.end(), [](const PersonView& a, const PersonView& b) { return a.camera < b.camera; });
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace mvreid
