#pragma once
// Which way a person faces, kept over a track. A flip-aware fusion cannot tell a person from the
// same person with left and right exchanged (the whole tuple mirrored reprojects exactly the
// same), and a parts detector labels a person seen from behind as if seen from the front, so
// from one frame-set to the next the fused labelling may flip: the person's facing reverses,
// which nobody does in a fraction of a second. Per track, the labelling of each frame-set is
// chosen so that facings near in time agree.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "facing/facing_decision.hpp"  // facingDirection
#include "skeleton/skeleton.hpp"

namespace mvreid {

// Per frame of one track (times in seconds) whether to exchange left and right so that the
// facings of frames at most `windowSeconds` apart agree. Only clear verdicts count: two facings
// within 60 degrees agree, more than 120 degrees apart disagree (a fast turn between sparse
// frames says nothing). From the labelling as fused, a frame is flipped while it disagrees with
// its neighbours more than it agrees, until no frame changes (each flip raises the total
// agreement, so it ends); frames without a facing are never flipped and count for nobody. The
// labelling most frames agree with stays. `support` (empty, or one per frame) adds each frame's
// own evidence for its labelling as it is (facingSupport, log-odds; negative: for its mirror
// image), weighed as one clear neighbour per unit.
std::vector<bool> facingFlips(const std::vector<std::optional<Eigen::Vector3d>>& facing,
                              const std::vector<double>& times, double windowSeconds,
                              const std::vector<double>& support = {});

}  // namespace mvreid
