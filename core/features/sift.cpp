#include "features/sift.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "features/opencv_features_abi.h"
#include "util/error.hpp"
#include "util/plugin_library.hpp"

namespace mvreid {
namespace {

// OpenCV's SIFT, reached through the plugin libmvreid_opencv_features.so
// (features/opencv_features_abi.h), loaded on first use.
struct Plugin {
  int (*abi)() = nullptr;
  int (*sift)(const unsigned char*, int, int, size_t, const float*, int, float*, char*, size_t) = nullptr;
  std::string problem;  // why it could not be loaded ("" when loaded)
};

Plugin load() {
  Plugin p;
  const PluginLibrary lib = openPluginLibrary("OpenCV's features plugin", "libmvreid_opencv_features.so",
                                              "MVREID_OPENCV_FEATURES_PLUGIN", MVREID_OPENCV_FEATURES_BUILD_DIR);
  if (!lib.problem.empty()) {
    p.problem = lib.problem;
    return p;
  }
  p.problem = pluginInterfaceProblem("OpenCV's features plugin", lib,
                                     bindPluginFunction(lib, "mvreid_opencv_features_abi", p.abi) &&
                                     bindPluginFunction(lib, "mvreid_opencv_features_sift", p.sift),
                                     p.abi, MVREID_OPENCV_FEATURES_ABI);
  return p;  // kept loaded for the life of the process
}

const Plugin& plugin() {
  static std::once_flag once;
  static Plugin p;
  std::call_once(once, [] { p = load(); });
  if (!p.problem.empty()) throw Error("", "", "", "SIFT descriptors need " + p.problem);
  return p;
}

}  // namespace

std::vector<std::vector<float>> computeSift(const cv::Mat& image, const std::vector<SiftKeypoint>& keypoints) {
  std::vector<std::vector<float>> out;
  if (keypoints.empty()) return out;
  // SIFT builds a Gaussian pyramid of the whole input: work on the region the keypoints need
  // (the descriptor window reaches 6 * size * sqrt(2) * 5/8 from the centre; the margin also
  // covers the pyramid's blur), which gives the same descriptors at a fraction of the cost.
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f, reach = 0.f;
  for (const SiftKeypoint& k : keypoints) {
    x0 = std::min(x0, k.center.x), x1 = std::max(x1, k.center.x);
    y0 = std::min(y0, k.center.y), y1 = std::max(y1, k.center.y);
    reach = std::max(reach, 6.f * siftKeypointSize(k.patchSide) * 0.8839f);
  }
  const int margin = static_cast<int>(std::ceil(reach)) + 16;
  const cv::Rect roi = cv::Rect(cv::Point(static_cast<int>(std::floor(x0)) - margin, static_cast<int>(std::floor(y0)) - margin),
                                cv::Point(static_cast<int>(std::ceil(x1)) + margin + 1, static_cast<int>(std::ceil(y1)) + margin + 1)) &
                       cv::Rect(0, 0, image.cols, image.rows);
  const cv::Point2f shift = roi.empty() ? cv::Point2f() : cv::Point2f(static_cast<float>(roi.x), static_cast<float>(roi.y));
  const cv::Mat region = roi.empty() ? image : image(roi);
  cv::Mat grey;
  if (region.channels() == 3 || region.channels() == 4) {  // as cv::SIFT itself converts them
    cv::cvtColor(region, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = region;
  }
  if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U);
  const Plugin& p = plugin();
  std::vector<float> points;  // x, y, size
  points.reserve(3 * keypoints.size());
  for (const SiftKeypoint& k : keypoints) {
    points.push_back(k.center.x - shift.x);
    points.push_back(k.center.y - shift.y);
    points.push_back(siftKeypointSize(k.patchSide));
  }
  std::vector<float> desc(128 * keypoints.size());
  char error[256] = {};
  if (!p.sift(grey.data, grey.rows, grey.cols, grey.step[0], points.data(), static_cast<int>(keypoints.size()), desc.data(),
              error, sizeof error))
    throw std::runtime_error(error);
  out.reserve(keypoints.size());
  for (std::size_t i = 0; i < keypoints.size(); ++i) out.emplace_back(desc.begin() + 128 * i, desc.begin() + 128 * (i + 1));
  return out;
}

}  // namespace mvreid
