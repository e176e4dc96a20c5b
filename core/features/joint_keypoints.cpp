#include "features/joint_keypoints.hpp"

#include <algorithm>
#include <cmath>

namespace mvreid {

std::optional<double> skeletonScale(const Skeleton2D& skeleton) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  int count = 0;
  for (int j = 0; j < kJointCount; ++j) {
    if (!skeleton.valid[j]) continue;
    const Eigen::Vector2d& p = skeleton.joints[j];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
    ++count;
  }
  if (count < 2) return std::nullopt;
  return std::max(y1 - y0, x1 - x0);
}

double patchSide(const Skeleton2D& skeleton, const KeypointOptions& options) {
  const std::optional<double> scale = skeletonScale(skeleton);
  const double side = scale ? *scale * options.patchFraction : options.minPatchSide;
  return std::clamp(side, options.minPatchSide, std::max(options.minPatchSide, options.maxPatchSide));
}

std::vector<JointKeypoint> jointKeypoints(const Skeleton2D& skeleton, cv::Size imageSize,
                                          const KeypointOptions& options) {
  std::vector<JointKeypoint> out;
  const double side = patchSide(skeleton, options);
  const cv::Rect image(0, 0, imageSize.width, imageSize.height);
  for (int j = 0; j < kJointCount; ++j) {
    if (!skeleton.valid[j]) continue;
    const double x = skeleton.joints[j].x(), y = skeleton.joints[j].y();
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    // Pixel centres are integers, so pixel i covers [i-0.5, i+0.5).
    if (x < -0.5 || y < -0.5 || x >= imageSize.width - 0.5 || y >= imageSize.height - 0.5) continue;
    const int x0 = static_cast<int>(std::lround(x - side / 2.0));
    const int y0 = static_cast<int>(std::lround(y - side / 2.0));
    const int s = std::max(1, static_cast<int>(std::lround(side)));
    const cv::Rect patch = cv::Rect(x0, y0, s, s) & image;
    if (patch.empty()) continue;
    out.push_back({j, cv::Point2f(static_cast<float>(x), static_cast<float>(y)), static_cast<float>(side), patch, cv::Mat()});
  }
  return out;
}

}  // namespace mvreid
