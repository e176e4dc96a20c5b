#include "synthetic/raster.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace mvreid::synthetic {
namespace {

constexpr int kShift = 4;
constexpr double kScale = 1 << kShift;

cv::Point fixedPoint(const Eigen::Vector2d& p) {
  return {static_cast<int>(std::lround(p.x() * kScale)), static_cast<int>(std::lround(p.y() * kScale))};
}

}  // namespace

cv::Scalar shadedColour(const cv::Vec3d& bgr, double brightness) {
  return cv::Scalar(std::clamp(bgr[0] * brightness, 0.0, 255.0), std::clamp(bgr[1] * brightness, 0.0, 255.0),
                    std::clamp(bgr[2] * brightness, 0.0, 255.0));
}

void fillPolygon(cv::Mat& image, const std::vector<Eigen::Vector2d>& points, const cv::Scalar& colour, int lineType) {
  std::vector<cv::Point> pts;
  pts.reserve(points.size());
  for (const auto& p : points) pts.push_back(fixedPoint(p));
  cv::fillConvexPoly(image, pts, colour, lineType, kShift);
}

void fillDisc(cv::Mat& image, const Eigen::Vector2d& centre, double radius, const cv::Scalar& colour, int lineType) {
  cv::circle(image, fixedPoint(centre), std::max(1, static_cast<int>(std::lround(radius * kScale))), colour, cv::FILLED,
             lineType, kShift);
}

void fillCapsule(cv::Mat& image, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double ra, double rb,
                 const cv::Scalar& colour, int lineType) {
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  if (len > 1e-6) {
    const Eigen::Vector2d n(-d.y() / len, d.x() / len);
    fillPolygon(image, {a + n * ra, b + n * rb, b - n * rb, a - n * ra}, colour, lineType);
  }
  fillDisc(image, a, ra, colour, lineType);
  fillDisc(image, b, rb, colour, lineType);
}

}  // namespace mvreid::synthetic
