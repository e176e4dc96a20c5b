#include "evaluation/crop_descriptors.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <optional>
#include <span>

#include "reid/metric_gallery.hpp"
#include "reid/view_descriptors.hpp"
#include "util/image_file.hpp"
#include "util/json_file.hpp"
#include "util/parallel_items.hpp"

namespace mvreid {

Eigen::MatrixXf describeCrops(const std::vector<CropItem>& items, const StripeDescriptorOptions& options, int threads,
                              const Progress& progress) {
  checkStripeDescriptorOptions(options);
  const int length = stripeDescriptorLength(options);
  Eigen::MatrixXf out(static_cast<Eigen::Index>(items.size()), length);
  forEachItem(items.size(), threads, progress, "describing crops", [&](std::size_t i) {
    const cv::Mat crop = readColourImage(items[i].path);
    const std::vector<float> d = stripeDescriptor(crop, {}, options);
    out.row(static_cast<Eigen::Index>(i)) = Eigen::Map<const Eigen::RowVectorXf>(d.data(), length);
  });
  return out;
}

MetricDescriptor cropMetricDescriptor(const CropVectorOptions& o) {
  if (o.stripe) return viewMetricDescriptor(o);
  return jointMetricDescriptor(o.joints, {{"joints_source", "parts detector on the crop"},
                                          {"person_height", o.crop.personHeight},
                                          {"pad_fraction", o.crop.padFraction},
                                          {"detector_threshold", o.crop.threshold}});
}

CropVectorOptions cropVectorOptionsFromMetric(const MetricDescriptor& d, const std::string& file) {
  CropVectorOptions o;
  static_cast<ViewVectorOptions&>(o) = viewVectorOptionsFromMetric(d, file);
  if (o.stripe) return o;
  const JsonReader r(file);
  auto number = [&](const char* f) {
    if (!d.parameters.contains(f) || !d.parameters[f].is_number())
      r.fail(std::string("descriptor.parameters.") + f, "expected a number");
    return d.parameters[f].get<double>();
  };
  o.crop.personHeight = number("person_height");
  o.crop.padFraction = number("pad_fraction");
  o.crop.threshold = number("detector_threshold");
  return o;
}

CropVectors describeCropVectors(const std::vector<CropItem>& items, const CropVectorOptions& o,
                                const PartsDetector* detector, int threads, const Progress& progress) {
  CropVectors out;
  if (o.stripe) {
    out.vectors = describeCrops(items, o.stripeOptions, threads, progress);
    return out;
  }
  if (!detector) throw std::invalid_argument("describeCropVectors: joint vectors need the parts detector");
  const std::vector<CropDetection> detections = detectCrops(*detector, items, o.crop, threads, progress);
  const std::vector<SkeletonSignature> signatures = cropSignatures(detections, items, o.joints);
  out.vectors = Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(items.size()), jointVectorLength(o.joints));
  for (std::size_t i = 0; i < items.size(); ++i) {
    out.undetected += !detections[i].detected;
    const Eigen::MatrixXf v = jointVectors(signatures[i], o.joints);
    if (v.rows() > 0) out.vectors.row(static_cast<Eigen::Index>(i)) = v.row(0);
  }
  return out;
}

std::vector<int> cropIdentityIndices(const std::vector<CropItem>& items) {
  std::map<std::string, int> ids;
  for (const CropItem& c : items) ids.emplace(c.identity, 0);
  int k = 0;
  for (auto& [name, index] : ids) index = k++;
  std::vector<int> out;
  out.reserve(items.size());
  for (const CropItem& c : items) out.push_back(ids.at(c.identity));
  return out;
}

ReidMetrics rankCrops(const Eigen::MatrixXf& qd, const std::vector<CropItem>& query, const Eigen::MatrixXf& gd,
                      const std::vector<CropItem>& gallery, const CropRankingOptions& options) {
  std::map<std::string, int> ids;
  for (const CropItem& g : gallery) ids.emplace(g.identity, static_cast<int>(ids.size()));
  // With a metric: one model per gallery crop, one view each.
  std::optional<MetricGallery> metricGallery;
  Eigen::MatrixXf queryProjected;
  if (options.metric) {
    metricGallery.emplace(options.metric);
    metricGallery->reserve(gallery.size(), 1);
    const Eigen::MatrixXf projected = metricGallery->project(gd);
    for (std::size_t g = 0; g < gallery.size(); ++g)
      metricGallery->addProjected(ids.at(gallery[g].identity), projected.row(static_cast<Eigen::Index>(g)));
    queryProjected = metricGallery->project(qd);
  }
  // Row-major copies for the plain distances: one descriptor contiguous in memory.
  using Rows = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Rows qr = options.metric ? Rows() : Rows(qd), gr = options.metric ? Rows() : Rows(gd);
  const std::size_t n = static_cast<std::size_t>(qd.cols());
  std::vector<QueryRanking> rankings;
  std::vector<double> dist(gallery.size());
  std::vector<std::size_t> order(gallery.size());
  for (std::size_t q = 0; q < query.size(); ++q) {
    const auto qi = static_cast<Eigen::Index>(q);
    if (metricGallery) {
      dist = metricGallery->projectedDistances(queryProjected.row(qi));
    } else {
      for (std::size_t g = 0; g < gallery.size(); ++g)
        dist[g] = descriptorDistance(std::span<const float>(qr.row(qi).data(), n),
                                     std::span<const float>(gr.row(static_cast<Eigen::Index>(g)).data(), n),
                                     options.distance);
    }
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return dist[a] < dist[b]; });
    const CropItem& item = query[q];
    QueryRanking r;
    const auto it = ids.find(item.identity);
    r.identity = it == ids.end() ? -1 : it->second;
    for (std::size_t g : order) {
      const CropItem& gi = gallery[g];
      if (gi.identity == item.identity && (gi.view == item.view || (options.crossCamera && gi.camera == item.camera)))
        continue;
      r.rankedIdentities.push_back(ids.at(gi.identity));
    }
    rankings.push_back(std::move(r));
  }
  return evaluateRankings(rankings);
}

}  // namespace mvreid
