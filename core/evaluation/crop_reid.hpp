#pragma once
// Single-view signatures of pedestrian crops (a re-identification set of 48x128 images):
// the crop is scaled so the person is about `personHeight` pixels tall (the scale the
// parts detector's model was trained at, PARSE people are ~150 px), padded so the detector
// sees the whole body, and the best candidate's joints give the keypoints of the signature.

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "evaluation/cmc.hpp"
#include "pose/parts_detector.hpp"
#include "reid/gallery.hpp"
#include "reid/skeleton_signature.hpp"
#include "util/progress.hpp"

namespace mvreid {

struct CropOptions {
  double personHeight = 150.0;  // crop height after scaling (the crop is the person's box)
  double padFraction = 0.25;    // border added on every side before detection (replicated)
  double threshold = -3.0;      // detector root threshold (low: every crop holds a person)
};

struct CropDetection {
  cv::Mat image;         // the scaled crop (BGR)
  Skeleton2D skeleton;   // in the scaled crop's pixels; joints outside it are invalid
  double score = 0.0;
  bool detected = false;
};

// The parts model the crop commands use by default: $MVREID_SHARED/models/PARSE_model.mat, else
// ../shared/models/PARSE_model.mat (the data README's layout).
std::filesystem::path defaultCropPartsModel();

CropDetection detectCropSkeleton(const PartsDetector& detector, const cv::Mat& crop, const CropOptions& options = {});

// One crop image of a crop set: identity = folder name, camera = the file name's prefix
// before '_' ("01" -> 1), angle = the rest ("01_3.png" -> 3).
struct CropItem {
  std::filesystem::path path;
  std::string identity;
  int camera = 0;
  std::string view;  // file stem, e.g. "01_3"
};

// Every image under dir/<identity>/ (.png, .jpg), sorted. Throws Error if there is none.
std::vector<CropItem> listCropSet(const std::filesystem::path& dir);

struct CropReidOptions {
  CropOptions crop;
  DescriptorOptions descriptor;
  MatchingOptions matching;
  // Gallery items left out of a query's ranking: the same image (same identity and file name,
  // the query set repeats gallery images) and, with crossCamera, every image of the query's
  // identity from the query's camera (the usual junk rule of re-identification benchmarks).
  bool crossCamera = false;
  int threads = 2;
};

struct CropReidResult {
  ReidMetrics metrics;
  int queryImages = 0, galleryImages = 0;
  int undetected = 0;  // crops where the detector found nothing (empty signature)
  std::vector<std::string> identities;
};

// The detector on every crop, `threads` crops at once (the one checked image reader: a cut or
// corrupt crop is an Error naming it). Reports per crop and honours cancel.
std::vector<CropDetection> detectCrops(const PartsDetector& detector, const std::vector<CropItem>& items,
                                       const CropOptions& options = {}, int threads = 2, const Progress& progress = {});

// The signature of each detected crop (one view, the crop's camera) for one descriptor.
std::vector<SkeletonSignature> cropSignatures(const std::vector<CropDetection>& detections,
                                              const std::vector<CropItem>& items, const DescriptorOptions& options);

// Ranks the gallery signatures for every query signature (options.matching; the exclusions above).
ReidMetrics rankCropSignatures(const std::vector<SkeletonSignature>& querySignatures, const std::vector<CropItem>& query,
                               const std::vector<SkeletonSignature>& gallerySignatures,
                               const std::vector<CropItem>& gallery, const CropReidOptions& options);

// detectCrops, cropSignatures and rankCropSignatures in one.
CropReidResult evaluateCropReid(const PartsDetector& detector, const std::vector<CropItem>& query,
                                const std::vector<CropItem>& gallery, const CropReidOptions& options);

}  // namespace mvreid
