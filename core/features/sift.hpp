#pragma once
// SIFT descriptors (OpenCV's cv::SIFT, Lowe 2004) at given keypoints with orientation 0:
// the keypoints come from the skeleton, which gives no orientation (§3.2.1). cv::SIFT is reached
// through the plugin libmvreid_opencv_features.so (features/opencv_features_abi.h), found as
// util/plugin_library.hpp says; computeSift throws Error naming it when it cannot be loaded.

#include <vector>

#include <opencv2/core.hpp>

namespace mvreid {

struct SiftKeypoint {
  cv::Point2f center;  // pixel, 0-based
  float patchSide = 16.f;  // the 4 x 4 descriptor grid spans this many pixels
};

// cv::KeyPoint::size for a descriptor grid spanning `patchSide` pixels: OpenCV's grid is
// 4 cells of 3 * size / 2 pixels, i.e. 6 * size wide. At least 1: OpenCV 4.6 writes past its
// buffer for keypoint sizes below 1 (seen with valgrind), so patches under 6 px are widened.
inline float siftKeypointSize(float patchSide) { return patchSide < 6.f ? 1.f : patchSide / 6.f; }

// 128-float descriptors, one per keypoint, in order (angle 0, octave 0). `image` is 8-bit,
// grey or BGR.
std::vector<std::vector<float>> computeSift(const cv::Mat& image, const std::vector<SiftKeypoint>& keypoints);

}  // namespace mvreid
