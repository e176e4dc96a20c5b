#include "overlay/view_overlays.hpp"

#include <algorithm>

#include "evaluation/pose_evaluation.hpp"
#include "fusion/fused_person_identity.hpp"

namespace mvreid {
namespace {

// The results' view of each rig camera (nullopt: the run has no such view).
std::vector<std::optional<std::size_t>> runViews(const Dataset& dataset, const FusionResults& run) {
  std::vector<std::optional<std::size_t>> out;
  for (const Camera& camera : dataset.rig.cameras) {
    const auto it = std::find(run.cameras.begin(), run.cameras.end(), camera.id);
    out.push_back(it == run.cameras.end() ? std::nullopt : std::optional(static_cast<std::size_t>(it - run.cameras.begin())));
  }
  return out;
}

// Per joint, whether the fused joint lies beyond the detection radius of the annotated one.
PerJoint<bool> beyondRadius(const Skeleton2D& fused, const PersonAnnotation& truth) {
  PerJoint<bool> far{};
  for (std::size_t j = 0; j < static_cast<std::size_t>(kJointCount); ++j) {
    const JointAnnotation& t = truth.joints[j];
    far[j] = t.labelled() && (fused.joints[j] - Eigen::Vector2d(t.x, t.y)).norm() > kDetectionRadiusPx;
  }
  return far;
}

OverlaySkeleton skeletonOf(OverlayKind kind, const Skeleton2D& skeleton, int identity) {
  OverlaySkeleton o;
  o.kind = kind;
  o.skeleton = skeleton;
  o.identity = identity;
  return o;
}

}  // namespace

int personIdentity(const Dataset& dataset, const std::string& person) {
  for (std::size_t i = 0; i < dataset.persons.size(); ++i)
    if (dataset.persons[i].id == person) return static_cast<int>(i);
  return 0;
}

namespace {

// The identities of a frame-set's fused people who are the persons `who` says ("": nobody).
std::vector<int> identitiesOf(const Dataset& dataset, const FrameSetFusionRecord& record,
                              const std::vector<std::string>& who) {
  std::vector<int> out;
  for (std::size_t i = 0; i < record.people.size(); ++i) {
    const FusedPersonRecord& p = record.people[i];
    out.push_back(who[i].empty() ? static_cast<int>(dataset.persons.size()) + (p.track ? *p.track : p.person)
                                 : personIdentity(dataset, who[i]));
  }
  return out;
}

}  // namespace

std::vector<int> fusedIdentities(const Dataset& dataset, const FusionResults& run, const FrameSetFusionRecord& record,
                                 const Annotations* annotations) {
  return identitiesOf(dataset, record, fusedPersonIdentities(record, run.cameras, annotations));
}

std::vector<ViewOverlays> frameSetOverlays(const FrameSetOverlayInput& in) {
  const Dataset& dataset = *in.dataset;
  std::vector<ViewOverlays> out(dataset.rig.cameras.size());
  const FrameSetFusionRecord* record = in.run ? in.run->find(in.frameset) : nullptr;
  const std::vector<std::string> who =
      record ? fusedPersonIdentities(*record, in.run->cameras, in.annotations) : std::vector<std::string>{};
  const std::vector<int> identity = record ? identitiesOf(dataset, *record, who) : std::vector<int>{};
  const auto views = in.run ? runViews(dataset, *in.run) : std::vector<std::optional<std::size_t>>(out.size());
  for (std::size_t c = 0; c < out.size(); ++c) {
    const std::string& camera = dataset.rig.cameras[c].id;
    ViewOverlays& o = out[c];
    if (in.candidates && c < in.candidates->size()) {
      // Faint, under the rest; the last candidate lowest.
      const ViewCandidateSet& set = (*in.candidates)[c];
      for (std::size_t i = set.candidates.size(); i-- > 0;)
        o.skeletons.push_back(skeletonOf(OverlayKind::Candidates, set.candidates[i].skeleton,
                                         i < set.owner.size() ? personIdentity(dataset, set.owner[i]) : kNoIdentity));
    }
    if (in.annotations)
      for (const PersonAnnotation* a : annotationsInView(*in.annotations, in.frameset, camera))
        if (a->person != in.person)
          o.skeletons.push_back(skeletonOf(OverlayKind::GroundTruth, a->skeleton(), personIdentity(dataset, a->person)));
    if (record && views[c]) {
      const std::size_t v = *views[c];
      for (std::size_t i = 0; i < record->people.size(); ++i) {
        const FusedPersonRecord& p = record->people[i];
        if (v >= p.pose.reprojected.size()) continue;
        OverlaySkeleton fused = skeletonOf(OverlayKind::Fused, p.pose.reprojected[v], identity[i]);
        if (const PersonAnnotation* truth =
                who[i].empty() || !in.annotations ? nullptr : findAnnotation(*in.annotations, in.frameset, camera, who[i])) {
          fused.jointFar = beyondRadius(p.pose.reprojected[v], *truth);
          o.jointsCompared = true;
        }
        fused.source = p.person;
        fused.track = p.track;
        fused.filled = p.filled;
        o.skeletons.push_back(std::move(fused));
        if (v < p.bestDetection.size() && p.bestDetection[v]) {
          OverlaySkeleton best = skeletonOf(OverlayKind::Detection, *p.bestDetection[v], identity[i]);
          best.dashed = true;
          o.skeletons.push_back(std::move(best));
        }
      }
    }
    if (in.annotations)
      if (const PersonAnnotation* a = findAnnotation(*in.annotations, in.frameset, camera, in.person)) o.annotation = *a;
    o.annotationIdentity = personIdentity(dataset, in.person);
  }
  for (const JointProposal& p : in.proposals)
    if (p.camera < out.size()) out[p.camera].proposals.push_back(p);
  return out;
}

std::vector<SceneSkeleton> frameSetSceneSkeletons(const FrameSetOverlayInput& in, const GroundTruth3D& truth) {
  std::vector<SceneSkeleton> out;
  for (const PersonPose3D* pose : truth.inFrameSet(in.frameset))
    out.push_back({pose->skeleton, personIdentity(*in.dataset, pose->person), true});
  if (const FrameSetFusionRecord* record = in.run ? in.run->find(in.frameset) : nullptr) {
    const std::vector<int> identity = fusedIdentities(*in.dataset, *in.run, *record, in.annotations);
    for (std::size_t i = 0; i < record->people.size(); ++i) out.push_back({record->people[i].pose.skeleton, identity[i], false});
  }
  return out;
}

PickedSkeleton pickedDetection(const FrameSetOverlayInput& in, std::size_t camera, const OverlaySkeleton& overlay) {
  PickedSkeleton picked;
  picked.frameset = in.frameset;
  picked.camera = camera;
  picked.skeleton = overlay.skeleton;
  const FrameSetFusionRecord* record = in.run ? in.run->find(in.frameset) : nullptr;
  if (overlay.kind != OverlayKind::Fused || !record) return picked;
  const auto views = runViews(*in.dataset, *in.run);
  for (const FusedPersonRecord& p : record->people) {
    if (p.person != overlay.source) continue;
    picked.everyView.assign(views.size(), std::nullopt);
    for (std::size_t c = 0; c < views.size(); ++c)
      if (views[c] && *views[c] < p.pose.reprojected.size()) picked.everyView[c] = p.pose.reprojected[*views[c]];
  }
  return picked;
}

}  // namespace mvreid
