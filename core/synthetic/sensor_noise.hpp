#pragma once
// The synthetic demo's sensor: Gaussian noise on the lit rendering, then 8-bit quantisation
// (saturating, as a sensor clips).

#include <opencv2/core.hpp>

namespace mvreid::synthetic {

inline constexpr double kSensorNoiseSigma = 3.0;  // grey levels

// CV_32FC3 in, CV_8UC3 out; draws from `noise` (one stream for the whole demo, so a seed gives
// the same frames).
cv::Mat exposeWithNoise(const cv::Mat& lit, cv::RNG& noise);

}  // namespace mvreid::synthetic
