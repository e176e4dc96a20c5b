#pragma once
// The 2D pose candidates of every view of one frame-set, from the detector a run is set to: the
// parts-based detector on the frame-set's images, the simulated one from the annotations, or
// detections another tool made and `mvreid import detections` stored in the dataset. One path
// for `mvreid fuse`, the studio's fusion panel and its candidate overlay, so all three see the
// same candidates.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "detection/simulated_detector.hpp"
#include "pose/parts_detector.hpp"
#include "pose/pose_candidate.hpp"
#include "util/json_file.hpp"
#include "util/progress.hpp"

namespace mvreid {

class DetectionSource;

enum class FusionDetector { Simulated, Pbd, Imported };

// "simulated" | "pbd" | "imported".
std::string_view fusionDetectorName(FusionDetector detector);
// Parses fusionDetectorName's names; anything else is an Error naming `field`.
FusionDetector fusionDetectorFromName(std::string_view name, const std::string& field = "detector");

// pbd: detection per view for fusion. Many candidates without suppression, so grouping sees the
// candidates around each person; NMS (the original uses 0.1) keeps one per person instead.
DetectOptions defaultFusionDetectOptions();

// Imported joints whose confidence is below this are left out (OpenPose marks a keypoint it did
// not find with 0; 0.3 is what Pose2Sim's triangulation takes by default).
inline constexpr double kDefaultMinConfidence = 0.3;

struct DetectorSpec {
  FusionDetector detector = FusionDetector::Simulated;
  SimulatedDetectorOptions simulated;  // noise, swaps, outliers, seed and k
  std::filesystem::path model;         // parts model (.mat) of the pbd detector
  DetectOptions pbd = defaultFusionDetectOptions();
  std::string source;                  // imported: detections source of the dataset; empty = the only one
  double minConfidence = kDefaultMinConfidence;  // imported: joints below it are left out
  bool operator==(const DetectorSpec&) const = default;
};

// As results record the detector: "simulated", "pbd", "imported:<source>".
std::string detectorName(const DetectorSpec& spec);

// Throws Error for a spec no detection can use, naming the option (fusion_run_options.hpp): simulated options out of
// range, pbd without a model or with detection sizes, overlap or candidates out of range, a
// confidence floor outside [0, 1].
void checkDetectorSpec(const DetectorSpec& spec);

struct FrameSetDetections {
  std::vector<ViewCandidates> views;            // per dataset camera, best score first
  std::vector<std::vector<std::string>> owner;  // per view and candidate: whose it is, where known (simulated)
};

// What a detector needs, loaded once for many frame-sets: the parts model, the ground truth of
// the simulated detector, the imported detections. Detecting is const and may run on several
// threads at once.
class FrameSetDetector {
public:
  // The simulated detector takes its ground truth from `truth` (which must outlive this), or
  // from the dataset's annotations file when it is null. Throws Error (checkDetectorSpec, a
  // missing model, annotations or detections source) before any detection.
  FrameSetDetector(const Dataset& dataset, const DetectorSpec& spec, const Annotations* truth = nullptr);
  ~FrameSetDetector();
  FrameSetDetector(FrameSetDetector&&) noexcept;

  const DetectorSpec& spec() const { return spec_; }
  // As recorded in results: "simulated", "pbd", "imported:<source>".
  std::string name() const;
  Json options() const;

private:
  friend FrameSetDetections detectFrameSet(const Dataset&, const FrameSet&, const FrameSetDetector&,
                                           const Progress&);
  DetectorSpec spec_;
  std::shared_ptr<const PartsDetector> parts_;
  std::shared_ptr<const Annotations> loadedTruth_;
  const Annotations* truth_ = nullptr;
  std::shared_ptr<const DetectionSource> imported_;
};

// Every view's candidates of `frameset`. Checks progress.cancel before every view and returns
// what it has when cancelled (the caller asks progress.cancelled()).
FrameSetDetections detectFrameSet(const Dataset& dataset, const FrameSet& frameset, const FrameSetDetector& detector,
                                  const Progress& progress = {});

}  // namespace mvreid
