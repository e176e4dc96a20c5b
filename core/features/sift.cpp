#include "features/sift.hpp"

#include <stdexcept>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

namespace mvreid {

std::vector<std::vector<float>> computeSift(const cv::Mat& image, const std::vector<SiftKeypoint>& keypoints) {
  std::vector<std::vector<float>> out;
  if (keypoints.empty()) return out;
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = image;
  }
  if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U);
  std::vector<cv::KeyPoint> kps;
  kps.reserve(keypoints.size());
  for (std::size_t i = 0; i < keypoints.size(); ++i) {
    cv::KeyPoint kp(keypoints[i].center, siftKeypointSize(keypoints[i].patchSide), 0.f);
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
