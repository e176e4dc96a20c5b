#pragma once
// Where the synthetic demo's people are over time: each walks its oval at a constant speed,
// starting where (and turning the way) that keeps everybody clear of everybody else.

#include <vector>

#include <Eigen/Core>

#include "synthetic/demo_people.hpp"
#include "synthetic/demo_random.hpp"

namespace mvreid::synthetic {

struct PathState {
  Eigen::Vector2d position;
  Eigen::Vector2d heading;  // unit
  double distance;          // metres walked since t = 0 (drives the gait)
};

// The oval's angle at fine time steps, advanced so that the walking speed is constant.
struct PathTrack {
  std::vector<double> theta;
  double step;  // seconds per entry
};

PathTrack trackPath(const PersonSpec& person, double startAngle, double duration);
PathState pathState(const PersonSpec& person, const PathTrack& track, double t);

// The smallest distance between two people over [0, duration] (sampled every 0.05 s).
double minimumClearance(const std::vector<PersonSpec>& people, const std::vector<PathTrack>& tracks, double duration);

// Sets each person's speed and direction and returns the tracks. People in their own quarters:
// the start points, speeds (+-15 %) and directions with the most clearance of up to 400 draws
// (enough once 0.7 m), so that people pass close and occlude each other but nobody walks
// through anybody. A crowd: each oval walked one way at one speed, the inner against the outer,
// its people evenly spaced along it.
std::vector<PathTrack> choosePaths(std::vector<PersonSpec>& people, double duration, DemoRng& rng);

}  // namespace mvreid::synthetic
