#pragma once
// The synthetic demo's rasteriser: convex polygons, discs and tapered limbs filled with
// subpixel precision (OpenCV's fixed-point drawing), anti-aliased or not.

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace mvreid::synthetic {

// BGR colour times a brightness, clamped to 8 bits.
cv::Scalar shadedColour(const cv::Vec3d& bgr, double brightness);

void fillPolygon(cv::Mat& image, const std::vector<Eigen::Vector2d>& points, const cv::Scalar& colour, int lineType);
void fillDisc(cv::Mat& image, const Eigen::Vector2d& centre, double radius, const cv::Scalar& colour, int lineType);
// A tapered limb: the trapezoid between two discs of radii ra and rb.
void fillCapsule(cv::Mat& image, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double ra, double rb,
                 const cv::Scalar& colour, int lineType);

}  // namespace mvreid::synthetic
