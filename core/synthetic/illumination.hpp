#pragma once
// The synthetic demo's lighting: every camera sees the room under its own illumination (a colour
// cast, an overall gain, a side-light gradient and vignetting), so colour descriptors must cope
// with what real rigs show.

#include <cstddef>

#include <opencv2/core.hpp>

namespace mvreid::synthetic {

struct Illumination {
  cv::Vec3d cast;   // BGR gains
  double gain;
  double gradient;  // brightness change from the left to the right edge
  double vignette;  // darkening at the corners
};

// The classic demo's three lights for cameras 0-2 (warm; dim and cool; bright, slightly green),
// then lights that differ in the same ways.
Illumination illuminationOf(std::size_t camera);

// Per-pixel BGR gains, CV_32FC3.
cv::Mat illuminationMap(const Illumination& light, int width, int height);

// The 8-bit rendering under the map's gains, CV_32FC3 (not yet clipped).
cv::Mat illuminate(const cv::Mat& image, const cv::Mat& map);

}  // namespace mvreid::synthetic
