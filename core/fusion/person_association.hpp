#pragma once
// Several people per frame-set (§2.3 fuses one person; the real multi-view data has several):
// per view the candidates are grouped into person hypotheses (NMS seeds and the candidates
// around each), hypotheses are associated across views by geometric consistency of the stable
// joints (head, neck, shoulders, hips: reprojection error and a plausible 3D torso), and each
// associated person is fused on its own.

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
  // Mean reprojection error of the stable joints allowed, as a fraction of the image diagonal.
  double maxErrorFraction = 0.03;
  // Plausible torso (metres): neck to hip centre; the head within 0.6 m of the neck.
  double minTorsoLength = 0.2, maxTorsoLength = 1.0;
  // Two people's necks are never closer than this (metres); closer groups are one person.
  double minPersonDistance = 0.3;
};

// A person seen across views: per view the index of its hypothesis (-1 where not seen).
struct PersonTrack {
  std::vector<int> hypothesis;
  double errorFraction = 0.0;  // stable-joint reprojection error / image diagonal
  int viewCount() const;
};

// Greedy agglomeration: view pairs sorted by consistency are merged while the merged group
// (at most one hypothesis per view) stays consistent. Only groups seen in >= 2 views are returned,
// most views first.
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
};

// Every person of one frame-set. `candidates` has one list per rig camera, as a detector
// returns them for the whole image.
std::vector<FusedPerson> fuseFrameSet(const Rig& rig, const std::vector<ViewCandidates>& candidates,
                                      const FrameSetFusionOptions& options = {});

}  // namespace mvreid
