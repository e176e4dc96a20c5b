#include "features/sift.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

namespace mvreid {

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
  if (region.channels() == 3) {
    cv::cvtColor(region, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = region;
  }
  if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U);
  std::vector<cv::KeyPoint> kps;
  kps.reserve(keypoints.size());
  for (std::size_t i = 0; i < keypoints.size(); ++i) {
    cv::KeyPoint kp(keypoints[i].center - shift, siftKeypointSize(keypoints[i].patchSide), 0.f);
    kp.octave = 0;
    kp.class_id = static_cast<int>(i);  // to map rows back should OpenCV reorder or drop any
    kps.push_back(kp);
  }
  thread_local cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
  cv::Mat desc;
  sift->compute(grey, kps, desc);
  out.assign(keypoints.size(), std::vector<float>(128, 0.f));
  if (desc.rows != static_cast<int>(kps.size())) throw std::runtime_error("SIFT: descriptor count mismatch");
  for (int r = 0; r < desc.rows; ++r) {
    const int id = kps[static_cast<std::size_t>(r)].class_id;
    const float* row = desc.ptr<float>(r);
    out[static_cast<std::size_t>(id)].assign(row, row + 128);
  }
  return out;
}

}  // namespace mvreid
