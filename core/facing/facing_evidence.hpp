#pragma once
// Evidence of which way a fused person faces, per view and per person (fusion/person_facing.hpp):
// - a face in the head region of a view (FaceDetector): a frontal face says the chest points
//   towards that camera, a profile one that it points across the view, to the image's left or
//   right;
// - the face keypoints of an imported detection in a view: nose and eyes seen say the face is
//   towards the camera, the nose with one ear only that the camera sees that side of the head;
// - the nose, triangulated from the views that see it, lies in front of the head: its direction
//   from the neck;
// - over a track's neighbouring frame-sets, people walk forwards: the direction of travel.
// Each is a horizontal direction (perpendicular to up) with its weight, the log-odds of its being
// the front (FacingWeights, measured per cue on annotated recordings: docs/accuracy.md).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "facing/face_detector.hpp"
#include "fusion/person_facing.hpp"
#include "geometry/camera.hpp"
#include "pose/pose_candidate.hpp"
#include "skeleton/skeleton.hpp"

namespace mvreid {

struct FacingWeights {
  double face = 2.0;
  double keypointsFrontal = 1.5;  // nose and both eyes
  double keypointsProfile = 1.0;  // nose and one ear, not the other
  double nose = 3.0;              // triangulated nose ahead of the neck
  double motion = 1.5;            // at fullSpeed and above
  // Motion counts from minSpeed (m/s), growing linearly to its full weight at fullSpeed.
  double minSpeed = 0.2, fullSpeed = 0.6;
  // Faces count from this cascade level weight (weaker ones are mostly not faces), and only on
  // the person whose expected face lies nearest to them, within this many head lengths (a head
  // region also holds the faces of the people behind).
  double minFaceLevel = 1.0;
  double maxFaceDistance = 0.5;
  // Keypoints count from this confidence; "not seen" is below missingConfidence.
  double keypointConfidence = 0.3, missingConfidence = 0.1;
  bool operator==(const FacingWeights&) const = default;
};

// Where a person's face is expected in a view: between the reprojected head top and neck, and
// how big a head is there (head top to neck, pixels). nullopt without both joints.
struct ExpectedFace {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double headLength = 0.0;
  // How far a face centre lies from it, in head lengths.
  double distance(const cv::Rect& box) const;
};
std::optional<ExpectedFace> expectedFace(const Skeleton2D& reprojected);

// The faces `detector` finds in the head region of one view (the region a head of that size
// takes around `face`), in image coordinates, at least weights.minFaceLevel each. None when the
// head is too small for the cascades.
std::vector<FaceDetection> facesInHeadRegion(const FaceDetector& detector, const cv::Mat& image, const ExpectedFace& face,
                                             const FacingWeights& weights = {});

// The faces found on one person in one view, as one piece of evidence: the frontal cascade alone
// says the face is towards the camera (from the skeleton's head, horizontally), a profile alone
// that it is turned across the view (65 degrees) towards the image's left or right, both a face
// three-quarters turned (35 degrees) that way. A profile found both ways says nothing more than
// a frontal face. nullopt without faces. `view` names the camera in the evidence.
std::optional<FacingEvidence> faceEvidence(const std::vector<FaceDetection>& faces, const Camera& camera,
                                           const std::string& view, const Skeleton3D& skeleton, const Eigen::Vector3d& up,
                                           const FacingWeights& weights = {});

// The evidence of one view's face keypoints (the keypoint labels are the detector's own).
std::optional<FacingEvidence> keypointEvidence(const FaceKeypoints& face, const Camera& camera, const std::string& view,
                                               const Skeleton3D& skeleton, const Eigen::Vector3d& up,
                                               const FacingWeights& weights = {});

// The nose triangulated from the views whose face keypoints see it (at least two; per view
// nullopt where there is none), ahead of the skeleton's neck.
std::optional<FacingEvidence> noseEvidence(const Rig& rig, const std::vector<std::optional<FaceKeypoints>>& faces,
                                           const Skeleton3D& skeleton, const Eigen::Vector3d& up,
                                           const FacingWeights& weights = {});

// The direction of travel `velocity` (metres per second, world) as evidence; nullopt below
// weights.minSpeed (horizontally).
std::optional<FacingEvidence> motionEvidence(const Eigen::Vector3d& velocity, const Eigen::Vector3d& up,
                                             const FacingWeights& weights = {});

}  // namespace mvreid
