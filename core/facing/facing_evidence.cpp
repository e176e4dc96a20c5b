#include "facing/facing_evidence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "facing/facing_decision.hpp"
#include "geometry/triangulation.hpp"

namespace mvreid {
namespace {

constexpr int kHead = static_cast<int>(Joint::Head);
constexpr int kNeck = static_cast<int>(Joint::Neck);

// The smallest face the cascades find (their training windows are 20-24 px).
constexpr int kMinFacePx = 20;
// A profile face is turned this far from the camera (degrees): between the frontal cascade's
// reach (about 30) and a full profile.
constexpr double kProfileAngleDeg = 65.0;
// A face both cascades find is turned about half as far.
constexpr double kThreeQuarterAngleDeg = 35.0;

// Towards the camera from the head (or the neck), horizontally.
std::optional<Eigen::Vector3d> towardsCamera(const Camera& camera, const Skeleton3D& s, const Eigen::Vector3d& up) {
  const int j = s.valid[kHead] ? kHead : kNeck;
  if (!s.valid[j]) return std::nullopt;
  return horizontalDirection(camera.centre() - s.joints[j], up);
}

// The chest turned from `towards` (the camera) by `degrees` towards the image's left (left =
// true) or right, horizontally.
std::optional<Eigen::Vector3d> profileDirection(const Camera& camera, const Eigen::Vector3d& towards,
                                                const Eigen::Vector3d& up, bool left, double degrees) {
  const Eigen::Vector3d imageRight = camera.R.row(0).transpose();
  const std::optional<Eigen::Vector3d> side = horizontalDirection(left ? Eigen::Vector3d(-imageRight) : imageRight, up);
  if (!side) return std::nullopt;
  const double a = degrees * M_PI / 180.0;
  return horizontalDirection(std::cos(a) * towards + std::sin(a) * *side, up);
}

std::string levelText(const char* what, double level) {
  char text[64];
  std::snprintf(text, sizeof text, "%s %.1f", what, level);
  return text;
}

}  // namespace

double ExpectedFace::distance(const cv::Rect& box) const {
  const Eigen::Vector2d c(box.x + 0.5 * box.width, box.y + 0.5 * box.height);
  return headLength > 0 ? (c - centre).norm() / headLength : std::numeric_limits<double>::infinity();
}

std::optional<ExpectedFace> expectedFace(const Skeleton2D& reprojected) {
  if (!reprojected.valid[kHead] || !reprojected.valid[kNeck]) return std::nullopt;
  const Eigen::Vector2d head = reprojected.joints[kHead], neck = reprojected.joints[kNeck];
  ExpectedFace f;
  f.headLength = (head - neck).norm();  // head top to the neck's base: about a face and a half
  f.centre = 0.5 * (head + neck);
  if (!(f.headLength > 0)) return std::nullopt;
  return f;
}

std::vector<FaceDetection> facesInHeadRegion(const FaceDetector& detector, const cv::Mat& image, const ExpectedFace& face,
                                             const FacingWeights& weights) {
  std::vector<FaceDetection> out;
  const double length = face.headLength;
  if (image.empty() || !(length >= kMinFacePx / 0.4)) return out;
  const double half = 0.9 * length;
  const cv::Rect region = cv::Rect(cv::Point(static_cast<int>(std::floor(face.centre.x() - half)), static_cast<int>(std::floor(face.centre.y() - half))),
                                   cv::Point(static_cast<int>(std::ceil(face.centre.x() + half)), static_cast<int>(std::ceil(face.centre.y() + half)))) &
                          cv::Rect(0, 0, image.cols, image.rows);
  const int minSize = std::max(kMinFacePx, static_cast<int>(0.3 * length));
  const int maxSize = static_cast<int>(1.3 * length);
  if (region.width < minSize || region.height < minSize) return out;
  cv::Mat grey;
  if (image.channels() == 1)
    grey = image(region).clone();
  else
    cv::cvtColor(image(region), grey, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  for (FaceDetection f : detector.detect(grey, minSize, maxSize)) {
    if (!(f.weight >= weights.minFaceLevel)) continue;
    f.box.x += region.x;
    f.box.y += region.y;
    out.push_back(f);
  }
  return out;
}

std::optional<FacingEvidence> faceEvidence(const std::vector<FaceDetection>& faces, const Camera& camera,
                                           const std::string& view, const Skeleton3D& skeleton, const Eigen::Vector3d& up,
                                           const FacingWeights& weights) {
  if (faces.empty()) return std::nullopt;
  const std::optional<Eigen::Vector3d> towards = towardsCamera(camera, skeleton, up);
  if (!towards) return std::nullopt;
  bool frontal = false, left = false, right = false;
  std::string detail;
  for (const FaceDetection& f : faces) {
    frontal = frontal || f.view == FaceView::Frontal;
    left = left || f.view == FaceView::ProfileLeft;
    right = right || f.view == FaceView::ProfileRight;
    detail += (detail.empty() ? "" : ", ") + levelText(std::string(faceViewName(f.view)).c_str(), f.weight);
  }
  FacingEvidence e;
  e.cue = FacingCue::Face;
  e.view = view;
  e.detail = detail;
  e.weight = weights.face;
  if (left == right) {
    e.direction = *towards;
    return e;
  }
  const auto d = profileDirection(camera, *towards, up, left, frontal ? kThreeQuarterAngleDeg : kProfileAngleDeg);
  if (!d) return std::nullopt;
  e.direction = *d;
  return e;
}

std::optional<FacingEvidence> keypointEvidence(const FaceKeypoints& face, const Camera& camera, const std::string& view,
                                               const Skeleton3D& skeleton, const Eigen::Vector3d& up,
                                               const FacingWeights& weights) {
  const std::optional<Eigen::Vector3d> towards = towardsCamera(camera, skeleton, up);
  if (!towards) return std::nullopt;
  const auto seen = [&](FacePoint p) { return face.at(p) >= weights.keypointConfidence; };
  const auto missing = [&](FacePoint p) { return face.at(p) < weights.missingConfidence; };
  const Eigen::Vector3d u = up.normalized();
  FacingEvidence e;
  e.cue = FacingCue::Keypoints;
  e.view = view;
  if (seen(FacePoint::Nose) && seen(FacePoint::LeftEye) && seen(FacePoint::RightEye)) {
    e.detail = "nose, eyes";
    e.direction = *towards;
    e.weight = weights.keypointsFrontal;
    return e;
  }
  const bool leftEar = seen(FacePoint::LeftEar) && missing(FacePoint::RightEar);
  const bool rightEar = seen(FacePoint::RightEar) && missing(FacePoint::LeftEar);
  if (seen(FacePoint::Nose) && (leftEar || rightEar)) {
    // The camera sees the side of that ear: the person's right (or left) points towards it,
    // and the chest, up x right, across the view.
    const Eigen::Vector3d right = leftEar ? Eigen::Vector3d(-*towards) : *towards;
    e.detail = leftEar ? "nose, left ear" : "nose, right ear";
    e.direction = u.cross(right).normalized();
    e.weight = weights.keypointsProfile;
    return e;
  }
  if (missing(FacePoint::Nose) && missing(FacePoint::LeftEye) && missing(FacePoint::RightEye) && seen(FacePoint::LeftEar) &&
      seen(FacePoint::RightEar)) {
    e.detail = "ears, no face";
    e.direction = -*towards;
    e.weight = weights.keypointsProfile;
    return e;
  }
  return std::nullopt;
}

std::optional<FacingEvidence> noseEvidence(const Rig& rig, const std::vector<std::optional<FaceKeypoints>>& faces,
                                           const Skeleton3D& skeleton, const Eigen::Vector3d& up,
                                           const FacingWeights& weights) {
  if (!skeleton.valid[kNeck]) return std::nullopt;
  std::vector<Observation> observations;
  for (std::size_t v = 0; v < faces.size() && v < rig.cameras.size(); ++v)
    if (faces[v] && faces[v]->at(FacePoint::Nose) >= weights.keypointConfidence)
      observations.push_back({v, faces[v]->point(FacePoint::Nose), faces[v]->at(FacePoint::Nose)});
  if (observations.size() < 2) return std::nullopt;
  const TriangulatedPoint nose = triangulate(rig, observations);
  if (!nose) return std::nullopt;
  const Eigen::Vector3d u = up.normalized();
  Eigen::Vector3d ahead = *nose.point - skeleton.joints[kNeck];
  ahead -= ahead.dot(u) * u;
  // A nose within a few centimetres of the neck's vertical (a head bowed over it, a bad
  // triangulation) says nothing.
  if (!(ahead.norm() >= 0.03)) return std::nullopt;
  FacingEvidence e;
  e.cue = FacingCue::Nose;
  char text[48];
  std::snprintf(text, sizeof text, "%zu views, %.0f mm ahead", observations.size(), 1000.0 * ahead.norm());
  e.detail = text;
  e.direction = ahead.normalized();
  e.weight = weights.nose;
  return e;
}

std::optional<FacingEvidence> motionEvidence(const Eigen::Vector3d& velocity, const Eigen::Vector3d& up,
                                             const FacingWeights& weights) {
  const Eigen::Vector3d u = up.normalized();
  const Eigen::Vector3d h = velocity - velocity.dot(u) * u;
  const double speed = h.norm();
  if (!(speed >= weights.minSpeed) || !(speed > 0)) return std::nullopt;
  FacingEvidence e;
  e.cue = FacingCue::Motion;
  char text[32];
  std::snprintf(text, sizeof text, "%.2f m/s", speed);
  e.detail = text;
  e.direction = h / speed;
  const double ramp = weights.fullSpeed > weights.minSpeed ? (speed - weights.minSpeed) / (weights.fullSpeed - weights.minSpeed) : 1.0;
  e.weight = weights.motion * std::clamp(ramp, 0.0, 1.0);
  return e;
}

}  // namespace mvreid
