#pragma once
// Whole-image descriptors of pedestrian crops (the stripe descriptor, features/stripe_descriptor.hpp)
// and their ranking: with a learned metric (metric_learning.hpp) or a plain distance, each query
// crop against every gallery crop, the same exclusions and metrics as evaluateCropReid.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "evaluation/cmc.hpp"
#include "features/descriptor.hpp"
#include "features/stripe_descriptor.hpp"
#include "evaluation/crop_reid.hpp"
#include "reid/metric_file.hpp"
#include "reid/metric_learning.hpp"
#include "reid/view_descriptors.hpp"
#include "util/progress.hpp"

namespace mvreid {

// What describes a whole crop as one vector: the stripe descriptor of the crop, or the joint vector
// (view_descriptors.hpp) of a signature at the joints the parts detector finds on it.
struct CropVectorOptions : ViewVectorOptions {
  CropOptions crop;  // joint vectors: how the detector sees the crop
};
// The metric descriptor of such vectors, and the options back from one (Error naming the field).
MetricDescriptor cropMetricDescriptor(const CropVectorOptions& options);
CropVectorOptions cropVectorOptionsFromMetric(const MetricDescriptor& descriptor, const std::string& file);

struct CropVectors {
  Eigen::MatrixXf vectors;  // one row per crop (zeros for a crop the detector found nothing on)
  int undetected = 0;
};
// One vector per crop; joint vectors need the detector (std::invalid_argument without one).
CropVectors describeCropVectors(const std::vector<CropItem>& items, const CropVectorOptions& options,
                                const PartsDetector* detector, int threads = 2, const Progress& progress = {});

// One descriptor a row, in `items` order. Reads every crop (Error naming the file for a bad one);
// reports per crop and honours cancel.
Eigen::MatrixXf describeCrops(const std::vector<CropItem>& items, const StripeDescriptorOptions& options,
                              int threads = 2, const Progress& progress = {});

// Identity of each crop as an integer, by the sorted identity names (the same name, the same number).
std::vector<int> cropIdentityIndices(const std::vector<CropItem>& items);

struct CropRankingOptions {
  std::shared_ptr<const LearnedMetric> metric;  // when set: the metric's distance (metric_gallery.hpp)
  DistanceKind distance = DistanceKind::Euclidean;  // without a metric (descriptorDistance)
  bool crossCamera = false;  // leave out gallery crops of the query's identity and camera
};

// Ranks the gallery for every query crop; a gallery crop of the query's identity and view (the same
// image, the query set repeats gallery images) is left out, as evaluateCropReid does.
ReidMetrics rankCrops(const Eigen::MatrixXf& queryDescriptors, const std::vector<CropItem>& query,
                      const Eigen::MatrixXf& galleryDescriptors, const std::vector<CropItem>& gallery,
                      const CropRankingOptions& options);

}  // namespace mvreid
