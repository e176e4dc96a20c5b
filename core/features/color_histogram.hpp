#pragma once
// Colour histograms of a patch (§3.2.3) and the four OpenCV compareHist measures, each
// turned into a distance where smaller is closer.

#include <span>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

namespace mvreid {

enum class ColorSpace {
  Rgb,  // 3D: R, G, B in [0,256)
  Hsv,  // 3D: OpenCV 8-bit HSV, H in [0,180), S and V in [0,256)
  Rg,   // 2D: rg-chromaticity r = R/(R+G+B), g = G/(R+G+B) in [0,1]; black counts as r = g = 1/3
};

struct HistogramOptions {
  ColorSpace space = ColorSpace::Rgb;
  // Bins per dimension; 0 means the default: 8 for RGB and HSV (8^3 = 512 bins), 16 for rg (256 bins).
  int binsPerDimension = 0;
};

int histogramBins(const HistogramOptions& options);     // bins per dimension actually used
int histogramLength(const HistogramOptions& options);   // total bins (bins^3 or bins^2)

// Histogram of the pixels of `patch` (a rectangle inside the 8-bit BGR image), bin index
// ((c0 * b) + c1) * b + c2 in the colour space's channel order (R,G,B / H,S,V / r,g),
// normalised to sum 1. With a mask (8-bit, of the patch's size, the patch inside the image) only
// its non-zero pixels count. Empty when no pixel counts.
std::vector<float> colorHistogram(const cv::Mat& bgr, cv::Rect patch, const HistogramOptions& options = {},
                                  const cv::Mat& mask = {});

enum class HistogramMetric { Correlation, ChiSquare, Intersection, Bhattacharyya };

// Distances with cv::compareHist semantics, `a` playing H1 (the query):
//   Correlation:   1 - compareHist(HISTCMP_CORREL)       in [0, 2]
//   ChiSquare:     compareHist(HISTCMP_CHISQR)           sum (a-b)^2 / a over a > 0
//   Intersection:  1 - compareHist(HISTCMP_INTERSECT)    in [0, 1] for histograms summing to 1
//   Bhattacharyya: compareHist(HISTCMP_BHATTACHARYYA)    already a distance in [0, 1]
double histogramDistance(std::span<const float> a, std::span<const float> b, HistogramMetric metric);

std::string_view histogramMetricName(HistogramMetric metric);  // "correlation", "chi-square", ...
std::string_view colorSpaceName(ColorSpace space);             // "rgb", "hsv", "rg"

}  // namespace mvreid
