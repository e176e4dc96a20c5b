#pragma once
// Identities carried across consecutive frame-sets: each frame-set's fused people are matched to
// the open tracks by 3D distance, gated, with one optimal assignment per frame-set (so two people
// crossing are not both given to the nearer track), and a track that misses frame-sets stays
// open for up to maxGap of them. Online: each frame-set is decided from the past alone, as a
// live system would.

#include <deque>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "skeleton/skeleton.hpp"
#include "tracking/tracking_options.hpp"

namespace mvreid {

// The assignment of rows to columns with the smallest total cost (Hungarian method, O(n^3)):
// per row its column, or -1. Costs above `maxCost` (e.g. infinity for a pair out of the gate)
// are never assigned.
std::vector<int> minimumCostAssignment(const std::vector<std::vector<double>>& cost,
                                       double maxCost = std::numeric_limits<double>::max());

// Where a track's joints are expected `seconds` after `last`, the skeleton moving at `velocity`.
Skeleton3D predictSkeleton(const Skeleton3D& last, const Eigen::Vector3d& velocity, double seconds);
// The median distance between the joints valid in both; infinity for fewer than 3 such joints.
double skeletonDistance(const Skeleton3D& a, const Skeleton3D& b);

class PersonTracker {
public:
  explicit PersonTracker(const TrackingOptions& options);

  // The tracks of the people of one frame-set taken `time` seconds into the recording at
  // position `step` of the run (0, 1, 2, ... in time order; gaps are counted in steps), one id
  // per person in their order. New people start new tracks (ids 0, 1, 2, ... in order of start).
  std::vector<int> update(int step, double time, const std::vector<Skeleton3D>& people);

  int trackCount() const { return nextId_; }

private:
  struct Track {
    int id = 0;
    int lastStep = 0;
    double lastTime = 0.0;
    Skeleton3D last;
    std::deque<std::pair<double, Eigen::Vector3d>> centres;  // recent (time, body centre)
    Eigen::Vector3d velocity() const;
  };
  TrackingOptions options_;
  std::vector<Track> open_;
  int nextId_ = 0;
};

}  // namespace mvreid
