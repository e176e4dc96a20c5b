#pragma once
// Several people per frame-set (§2.3 fuses one person; the real multi-view data has several):
// per view the candidates are grouped into person hypotheses (NMS seeds and the candidates
// around each), hypotheses are associated across views by geometric consistency of the stable
// joints (head, neck, shoulders, hips: reprojection error and a plausible 3D torso), and each
// associated person is fused on its own.

#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "fusion/floor_plane.hpp"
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
  // Two people never occupy the same space: a group whose torso axis (head, or neck, to hip
  // centre) passes closer than this (metres) to the axis of a person already taken is that
  // person again, e.g. the upper body detected as a whole, smaller person.
  double minPersonDistance = 0.3;
  // ... nor the same place in the images: a group whose torso axis lies within this fraction of
  // the torso's length in the image of a taken person's axis, in every view where both are in
  // the image and in at least `minOverlapViews` of them, is that person again (fused from
  // other views; on a rig around the people two of them overlap in a few views only).
  // minOverlapViews 0: off.
  double maxOverlapTorsoFraction = 0.6;
  int minOverlapViews = 3;
  // A group seen in fewer views than this must be confirmed by every other view where its torso
  // is in the image: a candidate there on its torso (within maxOverlapTorsoFraction). 0 =
  // automatic: 3 on rigs of 4 or more cameras (where fewer views are allowed only by a lower
  // minViews), none on smaller rigs.
  int confirmBelowViews = 0;
  // Where minViews is above 2 on a rig of 4 or more cameras: after the people of minViews views,
  // people of 2 views among the hypotheses left (a person partly behind others), each explained
  // by every other view whose image its torso is in, and by at least one: a candidate on its
  // torso there that no person taken holds, or a nearer person taken whose torso axis lies over
  // its own (it is hidden behind them). fuseFrameSet allows them only with a floor that refuses
  // implausible people, and asks them to stand on legs of their own.
  bool hiddenPairs = true;
  // Views a person must be seen in. 0 = automatic: 3 when the rig has at least 4 cameras (two
  // views agree by chance too often among several people), else 2.
  int minViews = 0;
  // Association is greedy: most views, then smallest error first. With look-ahead, of the
  // proposals with as many views as the best one, the one after which the greedy rest finds the
  // most people is taken (the best on ties). fuseFrameSet looks ahead only with a floor that
  // refuses implausible people: without one, look-ahead also finds people made of leftovers.
  bool lookAhead = true;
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
// returned (with hiddenPairs also people of two views, taken after them), most views first.
// `accept`, when given, has the last word on each proposal about to be taken: a refused one
// takes no hypothesis and the next best is tried.
std::vector<PersonTrack> associatePeople(const Rig& rig, const std::vector<ViewCandidates>& candidates,
                                         const std::vector<std::vector<PersonHypothesis>>& hypotheses,
                                         const AssociationOptions& options = {},
                                         const std::function<bool(const PersonTrack&)>& accept = {});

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
  // The floor under the people, when known (a run finds it in a first pass over its
  // frame-sets). Per view, the candidates whose feet are far from where the floor puts this
  // person's feet (below the hip centre) are left out, and when none is near, or the feet fall
  // outside the image, the view's legs are: a leg squeezed into the upper body or put on the
  // background does not reach fusion. An ankle that fusion leaves out (seen in one view) or
  // puts under the floor or far above it is placed where the rays of the views that see it meet
  // the floor, near the person.
  std::optional<FloorPlane> floor;
  // ... "far": the candidate's ankle midpoint (which a left/right swap leaves in place) more than
  // this fraction of the person's height in the view (head to feet) from the feet.
  double legTolerance = 0.15;
  // With a floor: a proposed person who does not stand on it once fused (stature or feet outside
  // `stance`) is refused during association, so its hypotheses stay free for the others.
  bool rejectImplausible = true;
  StanceLimits stance;
};

// Every person of one frame-set. `candidates` has one list per rig camera, as a detector
// returns them for the whole image.
std::vector<FusedPerson> fuseFrameSet(const Rig& rig, const std::vector<ViewCandidates>& candidates,
                                      const FrameSetFusionOptions& options = {});

}  // namespace mvreid
