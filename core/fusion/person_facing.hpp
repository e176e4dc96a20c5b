#pragma once
// Which way a fused person faces, with the evidence behind it: a skeleton's left and right are a
// tie the views cannot break (the whole tuple mirrored reprojects exactly the same), so the
// direction the chest points is decided by evidence of the front: faces found in the views,
// keypoints of the face an imported detector gave, the direction the person walks. Each piece of
// evidence is a horizontal direction in the world the chest points to as it says, with a weight
// (the log-odds of its being right, measured per cue on annotated recordings); core/facing
// gathers and weighs them.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace mvreid {

enum class FacingCue {
  Face,      // a frontal or profile face found in the head region of a view (cascade classifiers)
  Keypoints, // the face keypoints (nose, eyes, ears) of an imported detection in a view
  Nose,      // the nose triangulated in front of the head from the views' keypoints
  Motion,    // the direction of travel over the neighbouring frame-sets of the person's track
};

// "face" | "keypoints" | "nose" | "motion"; fromName throws Error naming `field` for others.
std::string_view facingCueName(FacingCue cue);
FacingCue facingCueFromName(std::string_view name, const std::string& field = "cue");

struct FacingEvidence {
  FacingCue cue = FacingCue::Face;
  std::string view;                // the camera it was seen in; empty for nose and motion
  std::string detail;              // what was seen: "frontal", "profile_left", "nose, eyes", "0.8 m/s" ...
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // horizontal unit vector, world
  double weight = 0.0;             // log-odds of the direction being the front
};

struct PersonFacing {
  // The horizontal direction the chest points (unit, world), of the skeleton as it now is.
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  // The probability that the skeleton's left and right are the person's, given the evidence
  // (0.5: no evidence, nothing decided).
  double confidence = 0.5;
  // Left and right were exchanged as a whole from the labelling fusion gave.
  bool swapped = false;
  std::vector<FacingEvidence> evidence;
};

}  // namespace mvreid
