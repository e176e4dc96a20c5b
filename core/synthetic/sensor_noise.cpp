#include "synthetic/sensor_noise.hpp"

namespace mvreid::synthetic {

cv::Mat exposeWithNoise(const cv::Mat& lit, cv::RNG& noise) {
  cv::Mat n(lit.size(), CV_32FC3);
  noise.fill(n, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(kSensorNoiseSigma));
  cv::Mat exposed = lit + n;
  cv::Mat image;
  exposed.convertTo(image, CV_8UC3);  // saturates
  return image;
}

}  // namespace mvreid::synthetic
