#pragma once
// Projection of world points through a calibrated camera (with OpenCV's distortion model)
// and undistortion of pixels back to normalised image coordinates.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "geometry/camera.hpp"

namespace mvreid {

// Applies the distortion model to normalised coordinates (x/z, y/z): radial (rational),
// tangential, thin prism, then the tilt of the sensor, as OpenCV's projectPoints does.
Eigen::Vector2d distortNormalized(const Eigen::Vector2d& xn, const std::vector<double>& distortion);
// Inverts distortNormalized by Newton's method (converges for calibrated lenses).
Eigen::Vector2d undistortNormalized(const Eigen::Vector2d& xd, const std::vector<double>& distortion);

// Pixel of a world point (distortion applied). nullopt if the point is not in front of the camera.
std::optional<Eigen::Vector2d> projectPoint(const Camera& camera, const Eigen::Vector3d& X);
// Pixel of a world point without the in-front check (for drawing and errors).
Eigen::Vector2d projectPointUnchecked(const Camera& camera, const Eigen::Vector3d& X);

// Depth of a world point along the optical axis of the camera.
double depthInCamera(const Camera& camera, const Eigen::Vector3d& X);

// Pixel -> undistorted normalised coordinates (x/z, y/z) in the camera frame.
Eigen::Vector2d pixelToNormalized(const Camera& camera, const Eigen::Vector2d& pixel);
// Pixel -> unit viewing ray in the camera frame.
Eigen::Vector3d pixelToRay(const Camera& camera, const Eigen::Vector2d& pixel);
// Pixel -> undistorted pixel (same K, no distortion).
Eigen::Vector2d undistortPixel(const Camera& camera, const Eigen::Vector2d& pixel);

}  // namespace mvreid
