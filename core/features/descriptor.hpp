#pragma once
// One entry point for every descriptor of §3.2 at the joints of a skeleton, and their
// distances (all "smaller is closer").

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "features/color_histogram.hpp"
#include "features/joint_keypoints.hpp"
#include "skeleton/skeleton.hpp"

namespace mvreid {

enum class DescriptorKind { HistRgb, HistHsv, HistRg, Sift, Surf, Surf128 };

// Histogram measures (color_histogram.hpp) plus Euclidean for SIFT and SURF (the
// method's eq. 3.2 reads as an absolute sum, a misprint for the Euclidean distance).
enum class DistanceKind { Correlation, ChiSquare, Intersection, Bhattacharyya, Euclidean };

struct DescriptorOptions {
  DescriptorKind kind = DescriptorKind::HistRgb;
  int histogramBins = 0;  // per dimension, 0 = default (HistogramOptions)
  KeypointOptions keypoints;
};

bool isHistogram(DescriptorKind kind);
int descriptorLength(const DescriptorOptions& options);
// Throws Error naming --bins when a histogram would exceed kMaxHistogramCells (one is kept per
// joint, view and observation), before anything is allocated.
void checkDescriptorOptions(const DescriptorOptions& options);
// The natural distance of a descriptor: correlation for histograms, Euclidean otherwise.
DistanceKind defaultDistance(DescriptorKind kind);
// Histograms take the four histogram measures, SIFT/SURF only Euclidean.
bool distanceApplies(DescriptorKind kind, DistanceKind distance);

std::string_view descriptorName(DescriptorKind kind);  // "hist-rgb", "hist-hsv", "hist-rg", "sift", "surf", "surf128"
std::string_view distanceName(DistanceKind kind);      // "correlation", "chi-square", "intersection", "bhattacharyya", "euclidean"
std::optional<DescriptorKind> parseDescriptor(std::string_view name);
std::optional<DistanceKind> parseDistance(std::string_view name);
const std::vector<DescriptorKind>& allDescriptors();
const std::vector<DistanceKind>& allDistances();

struct JointDescriptorValue {
  int joint = 0;
  std::vector<float> values;
};

// Descriptors at the keypoints (one per keypoint whose patch is not empty), in keypoint order.
// Keypoints with a mask describe only its pixels: histograms count them alone; SIFT and SURF,
// whose windows are square, see every unmasked pixel replaced by the mean of the used ones
// (withUnmaskedPixelsFilled), so no background edge enters their gradients.
std::vector<JointDescriptorValue> describeKeypoints(const cv::Mat& bgr, const std::vector<JointKeypoint>& keypoints,
                                                    const DescriptorOptions& options);

// The image with every pixel outside the keypoints' masks (and outside the patches of keypoints
// without a mask) set to the mean colour of the pixels inside; the image itself when no
// keypoint has a mask.
cv::Mat withUnmaskedPixelsFilled(const cv::Mat& bgr, const std::vector<JointKeypoint>& keypoints);

// Keypoints of the skeleton in this image, then their descriptors.
std::vector<JointDescriptorValue> describeSkeleton(const cv::Mat& bgr, const Skeleton2D& skeleton,
                                                   const DescriptorOptions& options);

// Reference (unoptimised, double precision) distance; `a` is the query side.
double descriptorDistance(std::span<const float> a, std::span<const float> b, DistanceKind distance);

}  // namespace mvreid
