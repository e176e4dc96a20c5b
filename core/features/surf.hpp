#pragma once
// Upright SURF descriptors (Bay et al., 2008, §4; the method's §3.2.2) at given keypoints,
// implemented here because OpenCV's SURF is in the non-free module Debian does not build.
//
// For a keypoint at (x, y) with scale s (s = window / 20, see surfScaleForPatch):
//  - 20 x 20 sample points at (x + (i - 9.5) s, y + (k - 9.5) s), i, k = 0..19, each rounded
//    to the nearest pixel (std::lround);
//  - at each sample c, Haar wavelet responses of side L = max(2, 2 round(s)) over the square
//    [c - L/2, c + L/2 - 1]^2: dx = sum(right half) - sum(left half), dy = sum(bottom) - sum(top);
//    pixels outside the image repeat the border pixel (replicate); a response whose magnitude
//    is at most 1e-6 (|sum left| + |sum right|) is rounding noise and is taken as 0;
//  - both weighted by a Gaussian with sigma = 3.3 s of the sample's unrounded offset from (x, y);
//  - 4 x 4 sub-regions of 5 x 5 samples, each giving (sum dx, sum dy, sum |dx|, sum |dy|)
//    -> 64 values in sub-region order (row-major, top to bottom), or, extended (SURF-128),
//    (sum dx, sum |dx|) for dy < 0, the same for dy >= 0, (sum dy, sum |dy|) for dx < 0,
//    the same for dx >= 0 -> 128 values;
//  - the vector is scaled to unit length (left zero on a flat patch).
// The sums are evaluated with an integral image (double precision).

#include <vector>

#include <opencv2/core.hpp>

namespace mvreid {

struct SurfKeypoint {
  cv::Point2f center;  // pixel, 0-based
  float scale = 1.f;   // s: the descriptor window is 20 s wide
};

// s such that the 20 s window covers a patch of the given side.
inline float surfScaleForPatch(float patchSide) { return patchSide / 20.f; }

// Descriptors (64 or 128 floats each), one per keypoint, in order. `image` is 8-bit or
// float, one channel or BGR (converted to grey).
std::vector<std::vector<float>> computeSurf(const cv::Mat& image, const std::vector<SurfKeypoint>& keypoints,
                                            bool extended = false);

// The grey float image SURF works on (exposed so tests evaluate the same input).
cv::Mat surfGrey(const cv::Mat& image);

}  // namespace mvreid
