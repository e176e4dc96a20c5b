#include "pipeline/frameset_detection.hpp"

#include <cmath>

#include "detection/detection_source.hpp"
#include "detection/detection_source_io.hpp"
#include "pose/parts_model.hpp"
#include "util/error.hpp"
#include "util/limits.hpp"

namespace mvreid {

DetectOptions defaultFusionDetectOptions() {
  DetectOptions d;
  d.topK = 200;
  d.nms = false;
  return d;
}

std::string_view fusionDetectorName(FusionDetector detector) {
  switch (detector) {
    case FusionDetector::Simulated: return "simulated";
    case FusionDetector::Pbd: return "pbd";
    case FusionDetector::Imported: return "imported";
  }
  return "simulated";
}

FusionDetector fusionDetectorFromName(std::string_view name, const std::string& field) {
  if (name == "simulated") return FusionDetector::Simulated;
  if (name == "pbd") return FusionDetector::Pbd;
  if (name == "imported") return FusionDetector::Imported;
  throw Error("", "", field, "expected pbd, simulated or imported but got \"" + std::string(name) + "\"");
}

void checkDetectorSpec(const DetectorSpec& spec) {
  switch (spec.detector) {
    case FusionDetector::Simulated:
      if (spec.simulated.k < 1) throw Error("", "", "k", "expected at least 1 candidate per view");
      checkSimulatedDetectorOptions(spec.simulated);
      return;
    case FusionDetector::Pbd:
      if (spec.model.empty()) throw Error("", "", "model", "the parts-based detector needs a model (.mat)");
      if (spec.pbd.topK < 1 || spec.pbd.topK > kMaxDetectionsPerView)
        throw Error("", "", "candidates", "expected 1 to " + std::to_string(kMaxDetectionsPerView) +
                                                " candidates per view but got " + std::to_string(spec.pbd.topK));
      checkDetectOptions(spec.pbd);
      return;
    case FusionDetector::Imported:
      if (!(spec.minConfidence >= 0.0 && spec.minConfidence <= 1.0))
        throw Error("", "", "min_confidence", "expected a confidence in [0, 1]");
      return;
  }
}

FrameSetDetector::FrameSetDetector(const Dataset& dataset, const DetectorSpec& spec, const Annotations* truth)
    : spec_(spec), truth_(truth) {
  checkDetectorSpec(spec_);
  switch (spec_.detector) {
    case FusionDetector::Simulated:
      if (!truth_) {
        const auto path = dataset.folder / kAnnotationsFileName;
        if (!std::filesystem::exists(path))
          throw Error(path.string(), "", "", "the simulated detector needs the ground-truth annotations of the dataset");
        loadedTruth_ = std::make_shared<const Annotations>(loadAnnotations(path));
        truth_ = loadedTruth_.get();
      }
      break;
    case FusionDetector::Pbd:
      parts_ = std::make_shared<const PartsDetector>(readPartsModel(spec_.model.string()));
      break;
    case FusionDetector::Imported: {
      spec_.source = resolveDetectionSource(dataset, spec_.source, "source");
      const auto path = detectionSourcePath(dataset, spec_.source);
      auto source = std::make_shared<DetectionSource>(loadDetectionSource(path));
      if (source->cameras != dataset.cameras)
        throw Error(path.string(), "", "cameras", "detections of other cameras than the dataset's (import them again)");
      for (const auto& [index, views] : source->framesets)
        if (!dataset.findFrameSet(index))
          throw Error(path.string(), "frame-set " + std::to_string(index), "frameset",
                      "the dataset has no such frame-set (import the detections again)");
      imported_ = std::move(source);
      break;
    }
  }
}

FrameSetDetector::~FrameSetDetector() = default;
FrameSetDetector::FrameSetDetector(FrameSetDetector&&) noexcept = default;

std::string detectorName(const DetectorSpec& spec) {
  switch (spec.detector) {
    case FusionDetector::Simulated: return kSimulatedDetectorName;
    case FusionDetector::Pbd: return "pbd";
    case FusionDetector::Imported: return "imported:" + spec.source;
  }
  return "";
}

std::string FrameSetDetector::name() const { return detectorName(spec_); }

Json FrameSetDetector::options() const {
  switch (spec_.detector) {
    case FusionDetector::Simulated: return simulatedDetectorOptionsToJson(spec_.simulated);
    case FusionDetector::Pbd: {
      const DetectOptions& d = spec_.pbd;
      return {{"model", spec_.model.filename().string()},
              {"candidates", d.topK},
              {"threshold", d.threshold},
              {"target_width", d.targetWidth},
              {"target_height", d.targetHeight},
              {"scales", d.scales},
              {"nms", d.nms ? Json(d.nmsOverlap) : Json()}};
    }
    case FusionDetector::Imported:
      return {{"source", spec_.source},
              {"format", imported_->format},
              {"layout", imported_->layout},
              {"imported_from", imported_->importedFrom},
              {"min_confidence", spec_.minConfidence}};
  }
  return Json::object();
}

namespace {

// Joints under the floor leave the candidate; a detection with no joint left is no candidate.
ViewCandidates confidentJoints(const ViewCandidates& view, double floor) {
  ViewCandidates out;
  for (PoseCandidate c : view) {
    bool any = false;
    for (int j = 0; j < kJointCount; ++j) {
      if (c.skeleton.valid[j] && !(c.skeleton.confidence[j] >= floor)) c.skeleton.valid[j] = false;
      any = any || c.skeleton.valid[j];
    }
    if (any) out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

FrameSetDetections detectFrameSet(const Dataset& dataset, const FrameSet& frameset, const FrameSetDetector& detector,
                                  const Progress& progress) {
  const DetectorSpec& spec = detector.spec_;
  FrameSetDetections out;
  out.views.resize(dataset.cameras.size());
  out.owner.resize(dataset.cameras.size());
  const std::vector<ViewCandidates> imported =
      detector.imported_ ? detector.imported_->views(frameset.index) : std::vector<ViewCandidates>{};
  for (std::size_t v = 0; v < dataset.cameras.size() && !progress.cancelled(); ++v) {
    const std::string& cam = dataset.cameras[v];
    switch (spec.detector) {
      case FusionDetector::Simulated:
        for (auto& pc : simulateViewCandidatesByPerson(*detector.truth_, frameset.index, cam, spec.simulated))
          for (auto& c : pc.candidates) {
            out.views[v].push_back(std::move(c));
            out.owner[v].push_back(pc.person);
          }
        break;
      case FusionDetector::Pbd:
        out.views[v] = detector.parts_->detect(loadDatasetImage(dataset, frameset, cam), spec.pbd);
        break;
      case FusionDetector::Imported:
        out.views[v] = confidentJoints(imported[v], spec.minConfidence);
        break;
    }
  }
  return out;
}

}  // namespace mvreid
