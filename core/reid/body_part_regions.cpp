#include "reid/body_part_regions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "geometry/projection.hpp"

namespace mvreid {
namespace {

struct Segment {
  Eigen::Vector2d a, d;  // start and direction (end - start)
  double dd = 0.0;       // |d|^2
  int joint = 0;
  double distance2(double x, double y) const {
    const double px = x - a.x(), py = y - a.y();
    const double t = dd > 0 ? std::clamp((px * d.x() + py * d.y()) / dd, 0.0, 1.0) : 0.0;
    const double ex = px - t * d.x(), ey = py - t * d.y();
    return ex * ex + ey * ey;
  }
};

Segment segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int joint) {
  Segment s;
  s.a = a;
  s.d = b - a;
  s.dd = s.d.squaredNorm();
  s.joint = joint;
  return s;
}

}  // namespace

std::vector<JointKeypoint> bodyPartKeypoints(const Camera& camera, const Skeleton3D& skeleton, const cv::Mat& visible,
                                             const BodyShapeOptions& shape, int minPixels, const PerJoint<bool>& leaveOut) {
  std::vector<JointKeypoint> out;
  if (visible.empty() || visible.type() != CV_8UC1) return out;
  std::vector<Segment> segments;
  for (const BodyCapsule& c : bodyCapsules(skeleton, shape)) {
    const auto pa = projectPoint(camera, c.a), pb = projectPoint(camera, c.b);
    if (!pa || !pb || !pa->allFinite() || !pb->allFinite()) continue;
    const Eigen::Vector2d mid = (*pa + *pb) / 2.0;
    segments.push_back(segment(*pa, mid, c.jointA));
    segments.push_back(segment(mid, *pb, c.jointB));
  }
  if (segments.empty()) return out;

  const cv::Rect box = cv::boundingRect(visible);
  if (box.empty()) return out;
  // Per pixel of the box, the joint it belongs to (-1: not the person's).
  cv::Mat joint(box.size(), CV_8S, cv::Scalar(-1));
  PerJoint<int> count{};
  PerJoint<double> sumX{}, sumY{};
  PerJoint<cv::Rect> bounds{};
  for (int y = 0; y < box.height; ++y) {
    const uchar* v = visible.ptr<uchar>(box.y + y) + box.x;
    schar* j = joint.ptr<schar>(y);
    for (int x = 0; x < box.width; ++x) {
      if (!v[x]) continue;
      const double px = box.x + x, py = box.y + y;
      double best = std::numeric_limits<double>::infinity();
      int owner = -1;
      for (const Segment& s : segments) {
        const double d = s.distance2(px, py);
        if (d < best) best = d, owner = s.joint;
      }
      if (owner < 0 || leaveOut[static_cast<std::size_t>(owner)]) continue;
      j[x] = static_cast<schar>(owner);
      const std::size_t k = static_cast<std::size_t>(owner);
      bounds[k] = count[k] == 0 ? cv::Rect(box.x + x, box.y + y, 1, 1) : bounds[k] | cv::Rect(box.x + x, box.y + y, 1, 1);
      ++count[k];
      sumX[k] += px;
      sumY[k] += py;
    }
  }
  for (int j = 0; j < kJointCount; ++j) {
    const std::size_t k = static_cast<std::size_t>(j);
    if (count[k] < std::max(minPixels, 1)) continue;
    JointKeypoint kp;
    kp.joint = j;
    kp.patch = bounds[k];
    kp.mask = joint(kp.patch - box.tl()) == j;
    kp.center = cv::Point2f(static_cast<float>(sumX[k] / count[k]), static_cast<float>(sumY[k] / count[k]));
    kp.size = static_cast<float>(std::sqrt(static_cast<double>(count[k])));
    out.push_back(std::move(kp));
  }
  return out;
}

}  // namespace mvreid
