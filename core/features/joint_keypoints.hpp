#pragma once
// Keypoints at the joints of a 2D skeleton in one view (§3.1): one square patch per
// visible joint whose side follows the person's scale in that view, so that the patch
// stays on the body whether the person is near or far.

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "skeleton/skeleton.hpp"

namespace mvreid {

struct KeypointOptions {
  // Patch side as a fraction of the skeleton's 2D height (bounding box of the valid
  // joints, the larger of height and width so a bending person keeps a sane scale).
  // 0.15 of a 150 px person = 22 px: a patch that fits on a limb.
  double patchFraction = 0.15;
  double minPatchSide = 5.0;   // pixels; also used when fewer than two joints are valid
  double maxPatchSide = 256.0;  // pixels
};

struct JointKeypoint {
  int joint = 0;           // joint index (skeleton order)
  cv::Point2f center;      // pixel, 0-based
  float size = 0.f;        // nominal patch side in pixels (before clipping)
  cv::Rect patch;          // the square patch clipped at the image borders, never empty
  // The pixels of `patch` that describe the joint (8-bit, patch-sized, non-zero = used), e.g.
  // the joint's part of the person's body (reid/body_part_regions.hpp); empty = all of them.
  cv::Mat mask;
};

// The skeleton's scale in pixels (max of bbox height and width over valid joints), or
// nullopt when fewer than two joints are valid.
std::optional<double> skeletonScale(const Skeleton2D& skeleton);

// Patch side for a skeleton under the options.
double patchSide(const Skeleton2D& skeleton, const KeypointOptions& options = {});

// One keypoint per valid joint whose position lies inside the image; invalid joints and
// joints outside [0,w)x[0,h) give none. Sorted by joint.
std::vector<JointKeypoint> jointKeypoints(const Skeleton2D& skeleton, cv::Size imageSize,
                                          const KeypointOptions& options = {});

}  // namespace mvreid
