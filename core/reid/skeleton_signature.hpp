#pragma once
// Skeleton-based Person Signature (SPS, §3.1): for each of the 14 joints the descriptors
// of every view that sees it. A view is one image of the person (one camera in one
// frame-set); a gallery model built from several frame-sets holds several views per camera.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "features/descriptor.hpp"
#include "skeleton/skeleton.hpp"

namespace mvreid {

struct SignatureDescriptor {
  int camera = 0;  // camera index (FSM same-camera pairs compare this)
  int view = 0;    // view index within the signature, 0..viewCount()-1
  std::vector<float> values;
};

struct SkeletonSignature {
  DescriptorKind kind = DescriptorKind::HistRgb;
  PerJoint<std::vector<SignatureDescriptor>> joints{};

  void add(int joint, int camera, int view, std::vector<float> values);
  int viewCount() const;  // 1 + the largest view index (0 when empty)
  std::size_t descriptorCount() const;
  bool empty() const { return descriptorCount() == 0; }
  // Camera of each view (-1 for a view index without descriptors).
  std::vector<int> viewCameras() const;
  // Appends another signature's descriptors, renumbering its views after ours.
  void merge(const SkeletonSignature& other);
};

// One image of a person: the BGR image, the 2D skeleton in it and its camera.
struct PersonView {
  int camera = 0;
  cv::Mat image;  // BGR 8-bit
  Skeleton2D skeleton;
  // Where each joint is described, when something better than the square patch at the 2D joint
  // is known (reid/person_sampling.hpp: the joint's part of the body from the 3D skeleton, on
  // the person's pixels, occluded joints left out); nullopt = jointKeypoints(skeleton).
  std::optional<std::vector<JointKeypoint>> keypoints;
};

// The keypoints a view is described by: its own, or the squares at its 2D joints.
std::vector<JointKeypoint> viewKeypoints(const PersonView& view, const KeypointOptions& options = {});

// The pixels of the view's image that its keypoints describe (8-bit, image size, 255 = used by
// at least one joint): what a signature sees of the person, to show or to check.
cv::Mat describedPixels(const PersonView& view, const KeypointOptions& options = {});

// Signature of one person from its views (view i of the result = views[i]).
SkeletonSignature extractSignature(const std::vector<PersonView>& views, const DescriptorOptions& options);

// theta per joint (§3.1): weights of the joint distances, 0 excludes a joint (mask).
using JointTheta = PerJoint<double>;

// Parses theta: 14 comma-separated values (one per joint), 7 (one per joint group of
// Table 4.1) or "default"; throws Error naming `field` otherwise.
JointTheta parseTheta(const std::string& text, const std::string& field = "theta");

}  // namespace mvreid
