#include "synthetic/illumination.hpp"

#include <cmath>

namespace mvreid::synthetic {

Illumination illuminationOf(std::size_t camera) {
  static const Illumination kClassic[] = {
      {{0.88, 1.0, 1.08}, 1.0, 0.20, 0.25},   // warm
      {{1.10, 1.0, 0.90}, 0.78, -0.25, 0.35}, // dim and cool
      {{0.95, 1.06, 0.95}, 1.18, 0.10, 0.20}, // bright, slightly green
  };
  if (camera < 3) return kClassic[camera];
  const double c = static_cast<double>(camera);
  const double golden = c * 0.618034 - std::floor(c * 0.618034);
  return {{1.0 + 0.1 * std::sin(2.3 * c), 1.0 + 0.05 * std::sin(1.1 * c + 1.0), 1.0 + 0.1 * std::cos(2.3 * c)},
          0.8 + 0.4 * golden,
          0.25 * std::sin(1.7 * c),
          0.2 + 0.15 * std::abs(std::cos(0.9 * c))};
}

cv::Mat illuminationMap(const Illumination& light, int width, int height) {
  cv::Mat map(height, width, CV_32FC3);
  const double cx = (width - 1) / 2.0, cy = (height - 1) / 2.0, rmax = std::hypot(cx, cy);
  for (int y = 0; y < height; ++y) {
    auto* row = map.ptr<cv::Vec3f>(y);
    for (int x = 0; x < width; ++x) {
      const double r = std::hypot(x - cx, y - cy) / rmax;
      const double g = light.gain * (1.0 + light.gradient * (x / double(width - 1) - 0.5)) * (1.0 - light.vignette * r * r);
      row[x] = cv::Vec3f(float(g * light.cast[0]), float(g * light.cast[1]), float(g * light.cast[2]));
    }
  }
  return map;
}

cv::Mat illuminate(const cv::Mat& image, const cv::Mat& map) {
  cv::Mat lit;
  image.convertTo(lit, CV_32FC3);
  cv::multiply(lit, map, lit);
  return lit;
}

}  // namespace mvreid::synthetic
