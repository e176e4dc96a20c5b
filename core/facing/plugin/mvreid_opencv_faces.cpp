// libmvreid_opencv_faces.so: OpenCV's cascade classifiers behind the C interface of
// facing/opencv_faces_abi.h, loaded by facing/face_detector.cpp on first use.

#include <algorithm>
#include <exception>
#include <vector>

#include <opencv2/objdetect.hpp>

#include "facing/opencv_faces_abi.h"
#include "util/plugin_error.hpp"

using mvreid::reportPluginError;

extern "C" {

__attribute__((visibility("default"))) int mvreid_opencv_faces_abi(void) { return MVREID_OPENCV_FACES_ABI; }

__attribute__((visibility("default"))) void* mvreid_opencv_faces_load(const char* path, char* error, size_t error_size) {
  try {
    auto* cascade = new cv::CascadeClassifier();
    if (!cascade->load(path) || cascade->empty()) {
      delete cascade;
      reportPluginError("not a cascade classifier OpenCV can read", error, error_size);
      return nullptr;
    }
    return cascade;
  } catch (const std::exception& e) {
    reportPluginError(e.what(), error, error_size);
  } catch (...) {
    reportPluginError("unknown error", error, error_size);
  }
  return nullptr;
}

__attribute__((visibility("default"))) void mvreid_opencv_faces_free(void* cascade) {
  delete static_cast<cv::CascadeClassifier*>(cascade);
}

__attribute__((visibility("default"))) int mvreid_opencv_faces_detect(void* cascade, const unsigned char* grey, int rows,
                                                                     int cols, size_t step, double scale_factor,
                                                                     int min_neighbours, int min_size, int max_size,
                                                                     int* boxes, double* weights, int max_faces,
                                                                     char* error, size_t error_size) {
  try {
    const cv::Mat image(rows, cols, CV_8UC1, const_cast<unsigned char*>(grey), step);
    std::vector<cv::Rect> found;
    std::vector<int> levels;
    std::vector<double> levelWeights;
    static_cast<cv::CascadeClassifier*>(cascade)->detectMultiScale(
        image, found, levels, levelWeights, scale_factor, min_neighbours, 0, cv::Size(min_size, min_size),
        cv::Size(max_size, max_size), true);
    const int n = std::min(static_cast<int>(found.size()), max_faces);
    for (int i = 0; i < n; ++i) {
      const cv::Rect& r = found[static_cast<std::size_t>(i)];
      boxes[4 * i] = r.x, boxes[4 * i + 1] = r.y, boxes[4 * i + 2] = r.width, boxes[4 * i + 3] = r.height;
      weights[i] = i < static_cast<int>(levelWeights.size()) ? levelWeights[static_cast<std::size_t>(i)] : 0.0;
    }
    return n;
  } catch (const std::exception& e) {
    reportPluginError(e.what(), error, error_size);
  } catch (...) {
    reportPluginError("unknown error", error, error_size);
  }
  return -1;
}

}  // extern "C"
