#pragma once
// Keypoint layouts of other 2D pose detectors and their mapping onto the project's 14 joints.
// A layout is always named by the user: BODY_25 and BODY_25B have the same count and different
// orders, so a count says nothing.
//
// Mapping rules (each joint keeps its detector confidence; a derived joint takes the smaller
// confidence of the keypoints it comes from, and needs all of them):
// - shoulders, elbows, wrists, hips, knees, ankles: the layout's keypoint of that name;
// - head: the head top where the layout has one (body_25b, halpe_26), else the midpoint of the
//   ears, else of the eyes, else the nose (the head's centre rather than its top);
// - neck: the layout's neck (body_25, coco_18: the neck base; body_25b: the upper neck;
//   halpe_26: the neck), else (coco_17) the shoulders' midpoint.
// Keypoints with confidence 0 are "not found" (OpenPose's convention) and never map.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "skeleton/skeleton.hpp"

namespace mvreid {

enum class KeypointLayout { Body25, Body25B, Coco18, Halpe26, Coco17 };

// "body_25", "body_25b", "coco_18", "halpe_26", "coco_17".
std::string_view keypointLayoutName(KeypointLayout layout);
// Throws Error naming `field` for an unknown name, listing the known ones.
KeypointLayout keypointLayoutFromName(std::string_view name, const std::string& field = "layout");
// Number of keypoints a detection of this layout has.
int keypointCount(KeypointLayout layout);
// The layout's keypoint names in order ("nose", "left_eye", ...).
const std::vector<std::string>& keypointNames(KeypointLayout layout);

// One detected keypoint: pixels and confidence (0 = not found).
struct Keypoint {
  double x = 0, y = 0, confidence = 0;
};

// The 14 joints of one detection by the rules above; confidences in Skeleton2D::confidence.
// `keypoints` must have keypointCount(layout) entries.
Skeleton2D mapKeypoints(KeypointLayout layout, const std::vector<Keypoint>& keypoints);

// A user mapping for layouts the project does not know (DeepLabCut body parts): per joint the
// names of the keypoints it is (one) or the midpoint of (two or more); joints without a name
// are not mapped.
struct KeypointMapping {
  PerJoint<std::vector<std::string>> sources;
};
// The same rules with named keypoints (names not present leave the joint unmapped).
Skeleton2D mapNamedKeypoints(const KeypointMapping& mapping, const std::vector<std::string>& names,
                             const std::vector<Keypoint>& keypoints);

}  // namespace mvreid
