#pragma once
// Several people per frame-set (§2.3 fuses one person; the real multi-view data has several):
// per view the candidates are grouped into person hypotheses (NMS seeds and the candidates
// around each), hypotheses are associated across views by geometric consistency of the stable
// joints (head, neck, shoulders, hips: reprojection error and a plausible 3D torso), and each
// associated person is fused on its own.

#include <array>
#include <optional>
#include <vector>

#include "fusion/pose_fusion.hpp"

namespace mvreid {

// One person hypothesis in one view: candidate indices, the NMS seed (highest score) first.
struct PersonHypothesis {
  std::vector<int> members;
  int seed() const { return members.empty() ? -1 : members.front(); }
};

struct GroupingOptions {
  // A candidate joins a seed when the boxes around their joints overlap by this much (IoU).
  double minOverlap = 0.4;
  // ... or when their head, neck, shoulder and hip centres lie within this fraction of the seed's
  // height on average (mirror-invariant, insensitive to outlier joints).
  double maxAnchorDistance = 0.15;
};

// NMS over the candidates by score: the best remaining candidate seeds a hypothesis and takes
// every remaining candidate overlapping it; repeated until none is left.
std::vector<PersonHypothesis> groupCandidates(const ViewCandidates& candidates, const GroupingOptions& options = {});

struct AssociationOptions {
  // A view agrees with a person when the mean reprojection error of its stable joints is at most
  // this fraction of the image diagonal ...
  double maxErrorFraction = 0.03;
  // ... and at most this fraction of the person's height in that view (joint box of the
  // hypothesis), so a small, distant person is not matched with a loose pixel tolerance.
  double maxErrorHeightFraction = 0.15;
  // Plausible torso (metres): neck to hip centre; the head within 0.6 m of the neck.
  double minTorsoLength = 0.2, maxTorsoLength = 1.0;
  // Two people's necks are never closer than this (metres); closer groups are one person.
  double minPersonDistance = 0.3;
  // Views a person must be seen in. 0 = automatic: 3 when the rig has at least 4 cameras (two
  // views agree by chance too often among several people), else 2.
  int minViews = 0;
};

// The minimum number of views of `options` for a rig of `cameras` cameras.
int effectiveMinViews(const AssociationOptions& options, std::size_t cameras);

// A person seen across views: per view the index of its hypothesis (-1 where not seen).
struct PersonTrack {
  std::vector<int> hypothesis;
  double errorFraction = 0.0;  // stable-joint reprojection error / image diagonal
  // The triangulated stable points: head, neck, shoulder centre, hip centre (world, metres).
  std::array<std::optional<Eigen::Vector3d>, 4> anchors;
  int viewCount() const;
};

// Every pair of consistent hypotheses in two views proposes a person: its stable joints are
// triangulated and every other view adds the hypothesis that agrees best (if any agrees), one at
// a time while the whole group stays consistent. Proposals are taken greedily, most views and
// then smallest error first; a hypothesis belongs to one person, so the remaining proposals lose
// the taken hypotheses and are re-checked. Only people seen in >= effectiveMinViews views are
// returned, most views first.
std::vector<PersonTrack> associatePeople(const Rig& rig, const std::vector<ViewCandidates>& candidates,
                                         const std::vector<std::vector<PersonHypothesis>>& hypotheses,
                                         const AssociationOptions& options = {});

struct FusedPerson {
  PersonTrack track;
  std::vector<ViewCandidates> candidates;  // per view: the hypothesis' candidates (may be empty)
  std::vector<std::vector<int>> members;   // per view: their indices in the view's full list
  FusedPose pose;                          // `chosen` indices refer to the full per-view lists
};

struct FrameSetFusionOptions {
  FusionOptions fusion;
  GroupingOptions grouping;
  AssociationOptions association;
  // After association every candidate of a view whose stable joints agree with a person's
  // triangulated ones (within the association's tolerances, closest person wins) joins that
  // person's candidates, so fusion can choose among all of them and not only the NMS group.
  bool regather = true;
};

// Every person of one frame-set. `candidates` has one list per rig camera, as a detector
// returns them for the whole image.
std::vector<FusedPerson> fuseFrameSet(const Rig& rig, const std::vector<ViewCandidates>& candidates,
                                      const FrameSetFusionOptions& options = {});

}  // namespace mvreid
