#include "reid/person_sampling.hpp"

#include <cmath>
#include <map>

#include "features/joint_keypoints.hpp"
#include "fusion/fused_person_identity.hpp"
#include "geometry/projection.hpp"
#include "reid/body_part_regions.hpp"
#include "util/error.hpp"

namespace mvreid {

std::string_view patchPlacementName(PatchPlacement placement) {
  return placement == PatchPlacement::BodyParts ? "body" : "squares";
}

std::optional<PatchPlacement> parsePatchPlacement(std::string_view name) {
  if (name == "body") return PatchPlacement::BodyParts;
  if (name == "squares") return PatchPlacement::JointSquares;
  return std::nullopt;
}

void checkPersonSamplingOptions(const PersonSamplingOptions& o) {
  if (o.background == BackgroundSource::Median && o.backgroundFrames < 3)
    throw Error("", "person sampling", "background_frames",
                "a median needs at least 3 frame-sets (got " + std::to_string(o.backgroundFrames) + ")");
  if (o.background == BackgroundSource::Folder && o.backgroundFolder.empty())
    throw Error("", "person sampling", "background", "no folder of empty-scene images given");
  if (!std::isfinite(o.foreground.threshold) || o.foreground.threshold <= 0 || o.foreground.threshold >= 765)
    throw Error("", "person sampling", "foreground_threshold",
                "must be in (0, 765), the range of a summed BGR difference (got " + std::to_string(o.foreground.threshold) + ")");
  if (o.minJointPixels < 1)
    throw Error("", "person sampling", "min_joint_pixels", "must be at least 1 (got " + std::to_string(o.minJointPixels) + ")");
  checkBodyShapeOptions(o.body);
}

BackgroundModel loadBackground(const Dataset& dataset, const PersonSamplingOptions& options, const FusionResults* people,
                               const Progress& progress) {
  OccupiedPixels occupied;
  if (people)
    occupied = [&](const FrameSet& fs, std::size_t camera) -> cv::Mat {
      const FrameSetFusionRecord* record = people->find(fs.index);
      if (!record || record->people.empty()) return {};
      std::vector<Skeleton3D> skeletons;
      for (const FusedPersonRecord& p : record->people) skeletons.push_back(p.pose.skeleton);
      BodyShapeOptions wide = options.body;
      wide.scale *= 2.0;
      return renderBodies(dataset.rig.cameras[camera], skeletons, wide).owner >= 0;
    };
  switch (options.background) {
    case BackgroundSource::None: return {};
    case BackgroundSource::Median: return medianBackground(dataset, options.backgroundFrames, progress, occupied);
    case BackgroundSource::Folder: return backgroundFromFolder(dataset, options.backgroundFolder);
  }
  return {};
}

FusedObservations observationsFromFusion(const Dataset& dataset, const FusionResults& results,
                                         const Annotations* annotations, const PersonSamplingOptions& options,
                                         const Progress& progress) {
  checkPersonSamplingOptions(options);
  FusedObservations out;
  BackgroundModel background;
  if (options.masks()) {
    background = loadBackground(dataset, options, &results, progress);
    out.background = background.source;
  }
  // Views of the results in dataset camera order.
  std::vector<std::pair<std::size_t, std::size_t>> views;  // (dataset camera, results view)
  for (std::size_t c = 0; c < dataset.cameras.size(); ++c)
    for (std::size_t v = 0; v < results.cameras.size(); ++v)
      if (results.cameras[v] == dataset.cameras[c]) views.emplace_back(c, v);

  std::size_t done = 0;
  for (const FrameSetFusionRecord& record : results.framesets) {
    progress(done++, results.framesets.size(), "frame-set " + std::to_string(record.frameset));
    progress.throwIfCancelled();
    const FrameSet* fs = dataset.findFrameSet(record.frameset);
    if (!fs) throw Error("", "frame-set " + std::to_string(record.frameset), "frameset", "not in the dataset");
    const std::vector<std::string> identity = fusedPersonIdentities(record, results.cameras, annotations);
    std::vector<Skeleton3D> skeletons;
    for (const FusedPersonRecord& p : record.people) skeletons.push_back(p.pose.skeleton);
    std::map<std::string, PersonObservation> byPerson;
    for (std::size_t i = 0; i < identity.size(); ++i)
      if (identity[i].empty()) ++out.unidentified;

    for (const auto& [camera, view] : views) {
      const std::string& id = dataset.cameras[camera];
      if (!fs->images.count(id)) continue;
      const cv::Mat image = loadDatasetImage(dataset, *fs, id);
      const Camera& cam = dataset.rig.cameras[camera];
      BodiesInView bodies;
      cv::Mat foreground;
      if (options.masks() || options.leaveOutOccluded) bodies = renderBodies(cam, skeletons, options.body);
      if (options.masks() && !background.image(camera).empty() && background.image(camera).size() == image.size())
        foreground = foregroundMask(image, background.image(camera), options.foreground);
      for (std::size_t i = 0; i < identity.size(); ++i) {
        if (identity[i].empty()) continue;
        const FusedPersonRecord& p = record.people[i];
        if (view >= p.pose.reprojected.size()) continue;
        PersonView pv;
        pv.camera = static_cast<int>(camera);
        pv.image = image;
        pv.skeleton = p.pose.reprojected[view];
        PerJoint<bool> hidden{};
        if (options.leaveOutOccluded)
          for (int j = 0; j < kJointCount; ++j) {
            const std::size_t k = static_cast<std::size_t>(j);
            if (p.pose.skeleton.valid[k] && pv.skeleton.valid[k])
              hidden[k] = bodies.hiddenByOther(static_cast<int>(i), pv.skeleton.joints[k],
                                               depthInCamera(cam, p.pose.skeleton.joints[k]));
          }
        cv::Mat visible;
        if (options.masks()) {
          visible = bodies.visibleMask(static_cast<int>(i));
          if (!foreground.empty()) visible &= foreground;
        }
        if (options.placement == PatchPlacement::BodyParts) {
          pv.keypoints = bodyPartKeypoints(cam, p.pose.skeleton, visible, options.body, options.minJointPixels, hidden);
        } else if (options.maskSquares || options.leaveOutOccluded) {
          // The squares are sized by the whole skeleton, then the hidden joints are dropped.
          std::vector<JointKeypoint> squares;
          for (JointKeypoint& kp : jointKeypoints(pv.skeleton, image.size())) {
            if (hidden[static_cast<std::size_t>(kp.joint)]) continue;
            if (options.maskSquares) {
              kp.mask = visible(kp.patch).clone();
              if (cv::countNonZero(kp.mask) < options.minJointPixels) continue;
            }
            squares.push_back(std::move(kp));
          }
          pv.keypoints = std::move(squares);
        }
        PersonObservation& o = byPerson[identity[i]];
        o.frameset = record.frameset;
        o.person = identity[i];
        o.views.push_back(std::move(pv));
      }
    }
    for (auto& [person, o] : byPerson) out.observations.push_back(std::move(o));
  }
  progress(results.framesets.size(), results.framesets.size(), "done");
  std::sort(out.observations.begin(), out.observations.end(), [](const PersonObservation& a, const PersonObservation& b) {
    return a.frameset != b.frameset ? a.frameset < b.frameset : a.person < b.person;
  });
  return out;
}

}  // namespace mvreid
