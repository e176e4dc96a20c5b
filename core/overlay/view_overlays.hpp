#pragma once
// What the studio draws over a frame-set, computed without Qt: per camera view the annotated
// people, the current fusion run's people (reprojection, best detection, how far each joint lies
// from the person's annotation), every candidate of the detector, the editable annotation of the
// person being annotated and its proposals; for the 3D scene the true and fused skeletons. Each
// skeleton carries the identity its colour stands for, the same in every view and in the scene
// (fusion/fused_person_identity.hpp says who a fused person is). The views only draw this, and
// which detection a Shift+click picked is decided here too (pickedDetection).

#include <optional>
#include <string>
#include <vector>

#include "annotation/annotation_tool.hpp"
#include "annotation/joint_proposals.hpp"
#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "dataset/ground_truth.hpp"
#include "fusion/fusion_result.hpp"
#include "pose/pose_candidate.hpp"
#include "skeleton/skeleton.hpp"

namespace mvreid {

enum class OverlayKind { Detection = 0, Fused, Candidates, GroundTruth, Count };

// The identity of a skeleton nobody owns (a candidate of a real detector): drawn in a pale colour.
inline constexpr int kNoIdentity = -1;

struct OverlaySkeleton {
  OverlayKind kind = OverlayKind::GroundTruth;
  Skeleton2D skeleton;
  // What the colour stands for: a dataset person's index (personIdentity), a fused person who is
  // nobody past them (fusedIdentities), or kNoIdentity.
  int identity = 0;
  bool dashed = false;
  // Per joint, whether it lies beyond the detection radius (kDetectionRadiusPx) of the person's
  // annotation: drawn as a cross, the others as ringed discs. Unset: not compared.
  std::optional<PerJoint<bool>> jointFar;
  int source = -1;           // Fused: the fused person's index in its frame-set record
  std::optional<int> track;  // Fused: the person's track, drawn above it ("T2")
  bool filled = false;       // Fused: a filling of a gap of its track
};

// Every candidate of the detector in one view.
struct ViewCandidateSet {
  ViewCandidates candidates;
  std::vector<std::string> owner;  // simulated: whose annotation each candidate came from
};

struct ViewOverlays {
  std::vector<OverlaySkeleton> skeletons;  // in drawing order (the candidates under the others)
  bool jointsCompared = false;             // some fused person's joints carry jointFar (the legend)
  std::optional<PersonAnnotation> annotation;  // the person being annotated, editable
  int annotationIdentity = 0;
  std::vector<JointProposal> proposals;    // that person's, in this view
};

struct FrameSetOverlayInput {
  const Dataset* dataset = nullptr;  // its rig's cameras are the views; its persons the identities
  const Annotations* annotations = nullptr;
  int frameset = -1;
  std::string person;                // being annotated: drawn editable, not as an annotated person
  const FusionResults* run = nullptr;  // the run shown (nullptr: none)
  // Every candidate per view, drawn faint under the rest (nullptr: not shown).
  const std::vector<ViewCandidateSet>* candidates = nullptr;
  std::vector<JointProposal> proposals;  // of the person, in every view (JointProposal::camera)
};

// A dataset person's index among the dataset's persons (0 for one it does not list).
int personIdentity(const Dataset& dataset, const std::string& person);

// The identity of each fused person of a frame-set of `run`: the dataset person it is, else one
// past the persons by its track (or its index in the frame-set), so a person nobody knows keeps
// one colour along its track.
std::vector<int> fusedIdentities(const Dataset& dataset, const FusionResults& run, const FrameSetFusionRecord& record,
                                 const Annotations* annotations);

// One entry per camera of the dataset's rig.
std::vector<ViewOverlays> frameSetOverlays(const FrameSetOverlayInput& input);

struct SceneSkeleton {
  Skeleton3D skeleton;
  int identity = 0;
  bool groundTruth = false;
};

// The 3D scene's skeletons of the frame-set: the true poses, then the run's fused people.
std::vector<SceneSkeleton> frameSetSceneSkeletons(const FrameSetOverlayInput& input, const GroundTruth3D& truth);

// The detection picked with Shift+click: `overlay` of view `camera`; a fused person's brings
// its reprojection in every view of the rig.
PickedSkeleton pickedDetection(const FrameSetOverlayInput& input, std::size_t camera, const OverlaySkeleton& overlay);

}  // namespace mvreid
