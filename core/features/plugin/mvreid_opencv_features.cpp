// libmvreid_opencv_features.so: OpenCV's SIFT behind the C interface of
// features/opencv_features_abi.h, loaded by features/sift.cpp on first use.

#include <cstring>
#include <exception>
#include <vector>

#include <opencv2/features2d.hpp>

#include "features/opencv_features_abi.h"
#include "util/plugin_error.hpp"

using mvreid::reportPluginError;

extern "C" {

__attribute__((visibility("default"))) int mvreid_opencv_features_abi(void) { return MVREID_OPENCV_FEATURES_ABI; }

__attribute__((visibility("default"))) int mvreid_opencv_features_sift(const unsigned char* grey, int rows, int cols,
                                                                      size_t step, const float* keypoints, int count,
                                                                      float* out, char* error, size_t error_size) {
  try {
    const cv::Mat image(rows, cols, CV_8UC1, const_cast<unsigned char*>(grey), step);
    std::vector<cv::KeyPoint> kps;
    kps.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
      cv::KeyPoint kp(cv::Point2f(keypoints[3 * i], keypoints[3 * i + 1]), keypoints[3 * i + 2], 0.f);
      kp.octave = 0;
      kp.class_id = i;  // to map rows back should OpenCV reorder or drop any
      kps.push_back(kp);
    }
    thread_local cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
    cv::Mat desc;
    sift->compute(image, kps, desc);
    if (desc.rows != count || desc.cols != 128 || desc.type() != CV_32F) {
      reportPluginError("SIFT: descriptor count mismatch", error, error_size);
      return 0;
    }
    for (int r = 0; r < desc.rows; ++r)
      std::memcpy(out + 128 * static_cast<std::size_t>(kps[static_cast<std::size_t>(r)].class_id), desc.ptr<float>(r),
                  128 * sizeof(float));
    return 1;
  } catch (const std::exception& e) {
    reportPluginError(e.what(), error, error_size);
  } catch (...) {
    reportPluginError("unknown error", error, error_size);
  }
  return 0;
}

}  // extern "C"
