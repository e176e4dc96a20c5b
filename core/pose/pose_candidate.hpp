#pragma once
// A 2D pose candidate in one view: what a detector (real or simulated) proposes and
// what fusion consumes. Coordinates are pixels of the original image, 0-based.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "skeleton/skeleton.hpp"

namespace mvreid {

// One part box of the parts-based detector (corners inclusive, as the original draws them).
struct PartBox {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  int mixture = 0;  // 0-based
};

// The keypoints of the face, where a detector gives them (imported OpenPose, COCO and Halpe
// detections): evidence of which way the person faces (facing/). "Left" is the person's.
enum class FacePoint : int { Nose = 0, LeftEye, RightEye, LeftEar, RightEar };
constexpr int kFacePointCount = 5;

struct FaceKeypoints {
  std::array<Eigen::Vector2d, kFacePointCount> points = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                                          Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  std::array<double, kFacePointCount> confidence{};  // 0 = not found
  double at(FacePoint p) const { return confidence[static_cast<int>(p)]; }
  const Eigen::Vector2d& point(FacePoint p) const { return points[static_cast<int>(p)]; }
  bool any() const {
    for (double c : confidence)
      if (c > 0) return true;
    return false;
  }
};

struct PoseCandidate {
  Skeleton2D skeleton;          // 14 joints in project order
  double score = 0.0;           // detector confidence (higher is better)
  std::vector<PartBox> parts;   // the detector's part boxes, empty for simulated candidates
  int component = 0;            // detector component, 0-based
  std::optional<FaceKeypoints> face;  // imported detections of layouts with a face
};

// The candidates of one view, best score first.
using ViewCandidates = std::vector<PoseCandidate>;

}  // namespace mvreid
