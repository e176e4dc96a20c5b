#pragma once
// Where each joint of a person is described in one view, placed and sized by the 3D skeleton: the
// person's visible pixels are split among the joints by the nearest part of the projected body
// (the half of every bone next to a joint, the hand past the wrist, the shoe past the ankle, see
// bodyCapsules). A joint's patch is thus the stretch of limb or torso around it, as long as its
// bones and as wide as the body there, whatever the person's size, pose or distance; its mask
// keeps the floor, the walls and other people out.

#include <vector>

#include <opencv2/core.hpp>

#include "features/joint_keypoints.hpp"
#include "geometry/camera.hpp"
#include "reid/body_shape.hpp"

namespace mvreid {

// One keypoint per joint with at least `minPixels` pixels of `visible` (8-bit, image size, the
// person's own pixels in this view), skipping joints with `leaveOut` set: its patch is the
// bounding box of the joint's pixels, its mask those pixels, its centre their centroid and its
// size the side of a square of their area. Sorted by joint.
std::vector<JointKeypoint> bodyPartKeypoints(const Camera& camera, const Skeleton3D& skeleton, const cv::Mat& visible,
                                             const BodyShapeOptions& shape = {}, int minPixels = 25,
                                             const PerJoint<bool>& leaveOut = {});

}  // namespace mvreid
