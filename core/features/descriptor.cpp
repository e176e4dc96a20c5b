#include "features/descriptor.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "features/sift.hpp"
#include "util/error.hpp"
#include "util/limits.hpp"
#include "features/surf.hpp"

namespace mvreid {

bool isHistogram(DescriptorKind kind) {
  return kind == DescriptorKind::HistRgb || kind == DescriptorKind::HistHsv || kind == DescriptorKind::HistRg;
}

namespace {
HistogramOptions histogramOptions(const DescriptorOptions& options) {
  HistogramOptions h;
  h.space = options.kind == DescriptorKind::HistHsv  ? ColorSpace::Hsv
            : options.kind == DescriptorKind::HistRg ? ColorSpace::Rg
                                                     : ColorSpace::Rgb;
  h.binsPerDimension = options.histogramBins;
  return h;
}
}  // namespace

int descriptorLength(const DescriptorOptions& options) {
  if (isHistogram(options.kind)) return histogramLength(histogramOptions(options));
  if (options.kind == DescriptorKind::Surf) return 64;
  return 128;
}

void checkDescriptorOptions(const DescriptorOptions& options) {
  if (options.histogramBins < 0) throw Error("", "", "bins", "expected 0 (the default) or more bins per dimension");
  if (!isHistogram(options.kind)) return;
  const HistogramOptions h = histogramOptions(options);
  const long long bins = histogramBins(h);
  const long long cells = h.space == ColorSpace::Rg ? bins * bins : bins * bins * bins;
  if (cells > kMaxHistogramCells)
    throw Error("", "", "bins", std::to_string(bins) + " bins per dimension make " + std::to_string(cells) +
                                      " cells per histogram, more than " + std::to_string(kMaxHistogramCells) +
                                      " (at most 16 bins for RGB and HSV, 64 for rg)");
}

DistanceKind defaultDistance(DescriptorKind kind) {
  return isHistogram(kind) ? DistanceKind::Correlation : DistanceKind::Euclidean;
}

bool distanceApplies(DescriptorKind kind, DistanceKind distance) {
  return isHistogram(kind) ? distance != DistanceKind::Euclidean : distance == DistanceKind::Euclidean;
}

std::string_view descriptorName(DescriptorKind kind) {
  switch (kind) {
    case DescriptorKind::HistRgb: return "hist-rgb";
    case DescriptorKind::HistHsv: return "hist-hsv";
    case DescriptorKind::HistRg: return "hist-rg";
    case DescriptorKind::Sift: return "sift";
    case DescriptorKind::Surf: return "surf";
    case DescriptorKind::Surf128: return "surf128";
  }
  return "";
}

std::string_view distanceName(DistanceKind kind) {
  switch (kind) {
    case DistanceKind::Correlation: return "correlation";
    case DistanceKind::ChiSquare: return "chi-square";
    case DistanceKind::Intersection: return "intersection";
    case DistanceKind::Bhattacharyya: return "bhattacharyya";
    case DistanceKind::Euclidean: return "euclidean";
  }
  return "";
}

const std::vector<DescriptorKind>& allDescriptors() {
  static const std::vector<DescriptorKind> all = {DescriptorKind::HistRgb, DescriptorKind::HistHsv,
                                                  DescriptorKind::HistRg,  DescriptorKind::Sift,
                                                  DescriptorKind::Surf,    DescriptorKind::Surf128};
  return all;
}

const std::vector<DistanceKind>& allDistances() {
  static const std::vector<DistanceKind> all = {DistanceKind::Correlation, DistanceKind::ChiSquare,
                                                DistanceKind::Intersection, DistanceKind::Bhattacharyya,
                                                DistanceKind::Euclidean};
  return all;
}

std::optional<DescriptorKind> parseDescriptor(std::string_view name) {
  for (DescriptorKind k : allDescriptors())
    if (descriptorName(k) == name) return k;
  return std::nullopt;
}

std::optional<DistanceKind> parseDistance(std::string_view name) {
  for (DistanceKind k : allDistances())
    if (distanceName(k) == name) return k;
  return std::nullopt;
}

cv::Mat withUnmaskedPixelsFilled(const cv::Mat& bgr, const std::vector<JointKeypoint>& keypoints) {
  cv::Mat used(bgr.size(), CV_8U, cv::Scalar(0));
  bool masked = false;
  for (const JointKeypoint& kp : keypoints) {
    if (kp.mask.empty()) {
      used(kp.patch & cv::Rect(0, 0, bgr.cols, bgr.rows)).setTo(255);
    } else {
      masked = true;
      used(kp.patch) |= kp.mask;
    }
  }
  if (!masked || cv::countNonZero(used) == 0) return bgr;
  cv::Mat out(bgr.size(), bgr.type(), cv::mean(bgr, used));
  bgr.copyTo(out, used);
  return out;
}

std::vector<JointDescriptorValue> describeKeypoints(const cv::Mat& bgr, const std::vector<JointKeypoint>& keypoints,
                                                    const DescriptorOptions& options) {
  std::vector<JointDescriptorValue> out;
  if (keypoints.empty()) return out;
  out.reserve(keypoints.size());
  if (isHistogram(options.kind)) {
    const HistogramOptions h = histogramOptions(options);
    for (const JointKeypoint& kp : keypoints) {
      std::vector<float> hist = colorHistogram(bgr, kp.patch, h, kp.mask);
      if (!hist.empty()) out.push_back({kp.joint, std::move(hist)});
    }
    return out;
  }
  const cv::Mat image = withUnmaskedPixelsFilled(bgr, keypoints);
  std::vector<std::vector<float>> values;
  if (options.kind == DescriptorKind::Sift) {
    std::vector<SiftKeypoint> kps;
    for (const JointKeypoint& kp : keypoints) kps.push_back({kp.center, kp.size});
    values = computeSift(image, kps);
  } else {
    std::vector<SurfKeypoint> kps;
    for (const JointKeypoint& kp : keypoints) kps.push_back({kp.center, surfScaleForPatch(kp.size)});
    values = computeSurf(image, kps, options.kind == DescriptorKind::Surf128);
  }
  for (std::size_t i = 0; i < keypoints.size(); ++i) out.push_back({keypoints[i].joint, std::move(values[i])});
  return out;
}

std::vector<JointDescriptorValue> describeSkeleton(const cv::Mat& bgr, const Skeleton2D& skeleton,
                                                   const DescriptorOptions& options) {
  return describeKeypoints(bgr, jointKeypoints(skeleton, bgr.size(), options.keypoints), options);
}

double descriptorDistance(std::span<const float> a, std::span<const float> b, DistanceKind distance) {
  switch (distance) {
    case DistanceKind::Correlation: return histogramDistance(a, b, HistogramMetric::Correlation);
    case DistanceKind::ChiSquare: return histogramDistance(a, b, HistogramMetric::ChiSquare);
    case DistanceKind::Intersection: return histogramDistance(a, b, HistogramMetric::Intersection);
    case DistanceKind::Bhattacharyya: return histogramDistance(a, b, HistogramMetric::Bhattacharyya);
    case DistanceKind::Euclidean: {
      if (a.size() != b.size()) throw std::invalid_argument("descriptorDistance: descriptors of different length");
      double s = 0;
      for (std::size_t i = 0; i < a.size(); ++i) {
        const double d = static_cast<double>(a[i]) - b[i];
        s += d * d;
      }
      return std::sqrt(s);
    }
  }
  return 0.0;
}

}  // namespace mvreid
