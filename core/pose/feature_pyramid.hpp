#pragma once
// The HOG feature pyramid of the parts-based detector, computed exactly as the original
// release does (its resize, reduce and features routines): levels at scales 2^(-i/interval),
// 32-dimensional features per cell (18 contrast-sensitive and 9 insensitive orientation
// bins, 4 texture/energy features, 1 boundary feature), padded with the boundary feature
// set to 1. Resize, reduce and HOG run in the kernel variants (pose/kernel_variant.hpp), each
// bit for bit the original's numerics.

#include <vector>

#include <opencv2/core/mat.hpp>

#include "pose/parts_model.hpp"

namespace mvreid {

// A colour image as the original sees it: RGB doubles 0..255, planar [channel][y][x].
struct RgbImage {
  int rows = 0, cols = 0;
  std::vector<double> data;
  double* plane(int c) { return data.data() + static_cast<std::size_t>(c) * rows * cols; }
  const double* plane(int c) const { return data.data() + static_cast<std::size_t>(c) * rows * cols; }
};

// From an OpenCV image: 8-bit BGR, BGRA or grey (grey is replicated into three channels).
RgbImage rgbImageFromMat(const cv::Mat& image);

// The original's anti-aliased subsampling (each output pixel averages the source area it
// covers); scale <= 1, output size round(size * scale).
RgbImage resizeImage(const RgbImage& src, double scale);
// Half size (rounded) with the 5-tap binomial filter of Burt & Adelson.
RgbImage reduceImage(const RgbImage& src);

// A map of kFeatureDims-dimensional cells, [y][x][channel] (channel fastest).
struct FeatureMap {
  int rows = 0, cols = 0;
  std::vector<float> data;
  float* cell(int y, int x) { return data.data() + (static_cast<std::size_t>(y) * cols + x) * kFeatureDims; }
  const float* cell(int y, int x) const {
    return data.data() + (static_cast<std::size_t>(y) * cols + x) * kFeatureDims;
  }
};

// HOG features of an image with cells of sbin pixels: round(rows/sbin)-2 by round(cols/sbin)-2 cells.
FeatureMap computeHogFeatures(const RgbImage& image, int sbin);

struct FeaturePyramid {
  std::vector<FeatureMap> levels;  // padded
  std::vector<double> scales;      // image pixels per cell at each level (sbin / resize factor)
  int padx = 0, pady = 0;          // padding in cells (plus one cell of the feature border)
  int imageRows = 0, imageCols = 0;
  int interval = 0;
};

// threads > 1 computes the interval's octave chains in parallel.
FeaturePyramid buildFeaturePyramid(const RgbImage& image, const PartsModel& model, int threads = 1);

}  // namespace mvreid
