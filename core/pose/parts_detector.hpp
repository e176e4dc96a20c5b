#pragma once
// Detection with a flexible-mixtures-of-parts model: filter responses on every pyramid
// level, message passing from the leaves to the root with generalised distance transforms
// and mixture co-occurrence biases, back-tracking of every root location above threshold
// into part boxes, non-maximum suppression, and the mapping to the 14-joint skeleton.
// The numerics and the order of candidates follow the original release (detect_fast).

#include <array>
#include <memory>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "pose/feature_pyramid.hpp"
#include "pose/parts_model.hpp"
#include "options/option_set.hpp"
#include "pose/pose_candidate.hpp"

namespace mvreid {

// One detection in the pixels of the image it was detected in (0-based, corners inclusive).
struct PartsDetection {
  std::vector<PartBox> parts;  // in model part order, mixtures 0-based
  int component = 0;           // 0-based
  double score = 0.0;
  int level = 0;               // pyramid level of the root (0-based)
};

// Milliseconds per stage of one detection.
struct DetectionTimings {
  double resize = 0, pyramid = 0, filters = 0, messages = 0, backtrack = 0, nms = 0, total = 0;
};

struct DetectOptions {
  // Root score threshold; the original's demo uses min(model.thresh, -1).
  double threshold = -1.0;
  // Downscale by f = max(targetWidth / w, targetHeight / h) before detecting (§2.2) when f < 1;
  // results are scaled back by 1/f to the input image.
  bool downscale = true;
  double targetWidth = 320, targetHeight = 240;
  // Candidates kept: the topK best by score (topK <= 0: all), or with nms the ones kept by
  // non-maximum suppression at nmsOverlap (then topK also caps their number when > 0).
  int topK = 10;
  bool nms = false;
  double nmsOverlap = 0.1;
  // Detection sizes relative to the target (with downscale): {1, 1.5} detects at the target and
  // at 1.5 times it, so people too small for the model at the target size are found too. Each
  // size keeps its own candidates (suppression and topK apply per size); the lists are merged
  // best first.
  std::vector<double> scales = {1.0};
  int threads = 2;
  bool operator==(const DetectOptions&) const = default;
};

// The options above that a user sets, declared once (the fusion run includes them for its parts
// detector): target_width, target_height, scales, nms (unset: off), candidates (topK), threshold,
// threads.
const OptionSet<DetectOptions>& detectOptionSet();

// Throws Error for options no detection can use, naming the option: a detection
// size under 16x16 (when downscaling, at every scale), an overlap outside (0, 1], a threshold
// that is not finite, no thread, no scale or a scale that is not positive, scales without
// downscaling. topK is left to the caller (`detect` takes 0 for all candidates).
void checkDetectOptions(const DetectOptions& options);

// Joint of the project's skeleton -> 0-based part index whose box centre it is, for the
// 26-part full-body model (PARSE). Other models get no joints unless a mapping is given.
const std::array<int, kJointCount>& parse26JointParts();

// Joints at part box centres; valid only for parts that exist.
Skeleton2D partsToSkeleton(const std::vector<PartBox>& parts, const std::array<int, kJointCount>& jointParts);

// The original's greedy suppression (nms.m of release 1.4): of the kNmsMaxCandidates best, the
// best remaining candidate is picked and every candidate is dropped whose overlap with it exceeds
// `overlap`, the overlap being the largest over the parts of the part boxes' intersection over
// that candidate's own part box area (so a candidate lying inside the picked one goes, one that
// contains it may stay). Equal scores: the earlier candidate first. The picked one leaves the
// pool even at overlap 1, where nms.m would pick it forever.
// Returns indices into `detections`, best first.
inline constexpr int kNmsMaxCandidates = 10000;
std::vector<int> nonMaximumSuppression(const std::vector<PartsDetection>& detections, double overlap);

class PartsDetector {
public:
  explicit PartsDetector(PartsModel model);

  const PartsModel& model() const { return model_; }

  // Every candidate whose root score is >= threshold, in the original's order (level, then
  // component, then root position in column-major order).
  std::vector<PartsDetection> detectAll(const RgbImage& image, double threshold, int threads = 1,
                                        DetectionTimings* timings = nullptr) const;

  // The same on a pyramid already built.
  std::vector<PartsDetection> detectAll(const FeaturePyramid& pyramid, double threshold, int threads = 1,
                                        DetectionTimings* timings = nullptr) const;

  // The pipeline step: optional downscale, detect, keep candidates (see DetectOptions), map
  // to the skeleton and scale back to the input image. Best score first.
  ViewCandidates detect(const cv::Mat& bgrImage, const DetectOptions& options,
                        DetectionTimings* timings = nullptr) const;

  // As detect(), but returning the part-level detections (in input image pixels).
  std::vector<PartsDetection> detectParts(const cv::Mat& bgrImage, const DetectOptions& options,
                                          DetectionTimings* timings = nullptr) const;

  // Skeleton of a detection with this model's joint mapping (none for unknown layouts).
  PoseCandidate toCandidate(const PartsDetection& detection) const;

private:
  // detectParts at one detection size (options.scales ignored).
  std::vector<PartsDetection> detectPartsAtSize(const cv::Mat& bgrImage, const DetectOptions& options,
                                                DetectionTimings* timings) const;

  PartsModel model_;
  struct Packed;
  std::shared_ptr<const Packed> packed_;  // filters in the layout of the response kernel
  bool hasJointMap_ = false;
};

}  // namespace mvreid
