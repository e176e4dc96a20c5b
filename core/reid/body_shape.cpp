#include "reid/body_shape.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "geometry/projection.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

constexpr int J(Joint j) { return static_cast<int>(j); }

void checkLength(double value, const char* field) {
  if (!std::isfinite(value) || value < 0)
    throw Error("", "body shape", field, "must be a finite length of 0 or more metres (got " + std::to_string(value) + ")");
}

// A shape drawn into a region of the image at one depth.
struct Footprint {
  cv::Rect roi;
  cv::Mat mask;  // CV_8U, roi-sized
  float depth = 0.f;
};

void composite(BodiesInView& out, int person, const Footprint& f) {
  for (int y = 0; y < f.roi.height; ++y) {
    const uchar* m = f.mask.ptr<uchar>(y);
    short* o = out.owner.ptr<short>(f.roi.y + y) + f.roi.x;
    float* d = out.depth.ptr<float>(f.roi.y + y) + f.roi.x;
    for (int x = 0; x < f.roi.width; ++x)
      if (m[x] && f.depth < d[x]) d[x] = f.depth, o[x] = static_cast<short>(person);
  }
}

cv::Point toPixel(const Eigen::Vector2d& p, const cv::Point& origin) {
  return cv::Point(static_cast<int>(std::lround(p.x())) - origin.x, static_cast<int>(std::lround(p.y())) - origin.y);
}

// The tapered capsule between two projected ends, clipped to the image.
std::optional<Footprint> capsuleFootprint(const Camera& camera, const BodyCapsule& c, const cv::Size& image) {
  const auto pa = projectPoint(camera, c.a), pb = projectPoint(camera, c.b);
  if (!pa || !pb) return std::nullopt;
  const double da = depthInCamera(camera, c.a), db = depthInCamera(camera, c.b);
  const double f = camera.K(0, 0);
  const double ra = std::max(1.0, c.radius * f / da), rb = std::max(1.0, c.radius * f / db);
  const double x0 = std::min(pa->x() - ra, pb->x() - rb), x1 = std::max(pa->x() + ra, pb->x() + rb);
  const double y0 = std::min(pa->y() - ra, pb->y() - rb), y1 = std::max(pa->y() + ra, pb->y() + rb);
  if (!(std::isfinite(x0) && std::isfinite(x1) && std::isfinite(y0) && std::isfinite(y1))) return std::nullopt;
  const cv::Rect box(cv::Point(static_cast<int>(std::floor(std::max(x0, -1.0))), static_cast<int>(std::floor(std::max(y0, -1.0)))),
                     cv::Point(static_cast<int>(std::ceil(std::min(x1, image.width + 1.0))) + 1,
                               static_cast<int>(std::ceil(std::min(y1, image.height + 1.0))) + 1));
  Footprint fp;
  fp.roi = box & cv::Rect(0, 0, image.width, image.height);
  if (fp.roi.empty()) return std::nullopt;
  fp.mask = cv::Mat::zeros(fp.roi.size(), CV_8U);
  fp.depth = static_cast<float>(std::min(da, db));
  const cv::Point o = fp.roi.tl();
  cv::circle(fp.mask, toPixel(*pa, o), static_cast<int>(std::lround(ra)), 255, cv::FILLED);
  cv::circle(fp.mask, toPixel(*pb, o), static_cast<int>(std::lround(rb)), 255, cv::FILLED);
  const Eigen::Vector2d axis = *pb - *pa;
  if (axis.norm() > 1e-9) {
    const Eigen::Vector2d n = Eigen::Vector2d(-axis.y(), axis.x()).normalized();
    const cv::Point quad[4] = {toPixel(*pa + n * ra, o), toPixel(*pb + n * rb, o), toPixel(*pb - n * rb, o),
                               toPixel(*pa - n * ra, o)};
    cv::fillConvexPoly(fp.mask, quad, 4, 255);
  }
  return fp;
}

std::optional<Footprint> torsoFootprint(const Camera& camera, const Skeleton3D& s, const cv::Size& image) {
  const int corners[4] = {J(Joint::RightShoulder), J(Joint::LeftShoulder), J(Joint::LeftHip), J(Joint::RightHip)};
  std::vector<cv::Point> points;
  double depth = 0;
  for (int j : corners) {
    if (!s.valid[static_cast<std::size_t>(j)]) return std::nullopt;
    const auto p = projectPoint(camera, s.joints[static_cast<std::size_t>(j)]);
    if (!p || !p->allFinite() || std::abs(p->x()) > 1e6 || std::abs(p->y()) > 1e6) return std::nullopt;
    points.emplace_back(static_cast<int>(std::lround(p->x())), static_cast<int>(std::lround(p->y())));
    depth += depthInCamera(camera, s.joints[static_cast<std::size_t>(j)]) / 4.0;
  }
  Footprint fp;
  fp.roi = cv::boundingRect(points) & cv::Rect(0, 0, image.width, image.height);
  if (fp.roi.empty()) return std::nullopt;
  for (cv::Point& p : points) p -= fp.roi.tl();
  fp.mask = cv::Mat::zeros(fp.roi.size(), CV_8U);
  std::vector<cv::Point> hull;
  cv::convexHull(points, hull);
  cv::fillConvexPoly(fp.mask, hull, 255);
  fp.depth = static_cast<float>(depth);
  return fp;
}

}  // namespace

void checkBodyShapeOptions(const BodyShapeOptions& o) {
  checkLength(o.headRadius, "headRadius");
  checkLength(o.torsoRadius, "torsoRadius");
  checkLength(o.upperArmRadius, "upperArmRadius");
  checkLength(o.forearmRadius, "forearmRadius");
  checkLength(o.thighRadius, "thighRadius");
  checkLength(o.shankRadius, "shankRadius");
  checkLength(o.handLength, "handLength");
  checkLength(o.footLength, "footLength");
  if (!(o.scale > 0 && o.scale <= 5))
    throw Error("", "body shape", "body_scale", "must be in (0, 5] (got " + std::to_string(o.scale) + ")");
}

std::vector<BodyCapsule> bodyCapsules(const Skeleton3D& s, const BodyShapeOptions& o) {
  std::vector<BodyCapsule> out;
  const auto valid = [&](int j) { return s.valid[static_cast<std::size_t>(j)] && s.joints[static_cast<std::size_t>(j)].allFinite(); };
  const auto at = [&](int j) { return s.joints[static_cast<std::size_t>(j)]; };
  const auto add = [&](int a, int b, double radius) {
    if (valid(a) && valid(b)) out.push_back({at(a), at(b), radius * o.scale, a, b});
  };
  // Beyond an end joint along its limb: the hand past the wrist, the shoe past the ankle.
  const auto extend = [&](int from, int end, double length, double radius) {
    if (!valid(from) || !valid(end)) return;
    const Eigen::Vector3d d = at(end) - at(from);
    if (d.norm() < 1e-9) return;
    out.push_back({at(end), at(end) + d.normalized() * length * o.scale, radius * o.scale, end, end});
  };
  add(J(Joint::Head), J(Joint::Neck), o.headRadius);
  for (const auto& [a, b] : {std::pair{Joint::Neck, Joint::RightShoulder}, {Joint::Neck, Joint::LeftShoulder},
                             {Joint::RightShoulder, Joint::RightHip}, {Joint::LeftShoulder, Joint::LeftHip},
                             {Joint::RightHip, Joint::LeftHip}})
    add(J(a), J(b), o.torsoRadius);
  add(J(Joint::RightShoulder), J(Joint::RightElbow), o.upperArmRadius);
  add(J(Joint::LeftShoulder), J(Joint::LeftElbow), o.upperArmRadius);
  add(J(Joint::RightElbow), J(Joint::RightWrist), o.forearmRadius);
  add(J(Joint::LeftElbow), J(Joint::LeftWrist), o.forearmRadius);
  add(J(Joint::RightHip), J(Joint::RightKnee), o.thighRadius);
  add(J(Joint::LeftHip), J(Joint::LeftKnee), o.thighRadius);
  add(J(Joint::RightKnee), J(Joint::RightAnkle), o.shankRadius);
  add(J(Joint::LeftKnee), J(Joint::LeftAnkle), o.shankRadius);
  extend(J(Joint::RightElbow), J(Joint::RightWrist), o.handLength, o.forearmRadius);
  extend(J(Joint::LeftElbow), J(Joint::LeftWrist), o.handLength, o.forearmRadius);
  extend(J(Joint::RightKnee), J(Joint::RightAnkle), o.footLength, o.shankRadius);
  extend(J(Joint::LeftKnee), J(Joint::LeftAnkle), o.footLength, o.shankRadius);
  return out;
}

bool BodiesInView::hiddenByOther(int person, const Eigen::Vector2d& pixel, double depthAt) const {
  const int x = static_cast<int>(std::lround(pixel.x())), y = static_cast<int>(std::lround(pixel.y()));
  if (owner.empty() || x < 0 || y < 0 || x >= owner.cols || y >= owner.rows) return false;
  const short o = owner.at<short>(y, x);
  return o >= 0 && o != person && depth.at<float>(y, x) < depthAt;
}

cv::Mat BodiesInView::visibleMask(int person) const { return owner == person; }

BodiesInView renderBodies(const Camera& camera, const std::vector<Skeleton3D>& skeletons, const BodyShapeOptions& options) {
  const cv::Size image(camera.width, camera.height);
  BodiesInView out;
  out.owner = cv::Mat(image, CV_16S, cv::Scalar(-1));
  out.depth = cv::Mat(image, CV_32F, cv::Scalar(std::numeric_limits<float>::infinity()));
  for (std::size_t p = 0; p < skeletons.size(); ++p) {
    const int person = static_cast<int>(p);
    if (const auto torso = torsoFootprint(camera, skeletons[p], image)) composite(out, person, *torso);
    for (const BodyCapsule& c : bodyCapsules(skeletons[p], options))
      if (const auto fp = capsuleFootprint(camera, c, image)) composite(out, person, *fp);
  }
  return out;
}

}  // namespace mvreid
