#include "synthetic/walking_paths.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mvreid::synthetic {
namespace {

constexpr double kPi = std::numbers::pi;

// Position on the person's elliptic path at parameter angle theta.
Eigen::Vector2d pathPoint(const PersonSpec& p, double theta) {
  return p.centre + Eigen::Vector2d(p.a * std::cos(theta), p.b * std::sin(theta));
}

double pathSpeed(const PersonSpec& p, double theta) {  // |dP/dtheta|
  return std::hypot(p.a * std::sin(theta), p.b * std::cos(theta));
}

std::vector<PathTrack> chooseQuarterPaths(std::vector<PersonSpec>& people, double duration, DemoRng& rng) {
  const std::vector<PersonSpec> base = people;
  std::vector<PersonSpec> best = people;
  std::vector<PathTrack> bestTracks;
  double bestClearance = -1;
  for (int attempt = 0; attempt < 400; ++attempt) {
    std::vector<PersonSpec> trial = base;
    std::vector<PathTrack> tracks;
    for (PersonSpec& p : trial) {
      p.speed *= rng.uniform(0.85, 1.15);
      if (rng.uniform() < 0.5) p.direction = -p.direction;
      tracks.push_back(trackPath(p, rng.uniform(0, 2 * kPi), duration));
    }
    const double clearance = minimumClearance(trial, tracks, duration);
    if (clearance > bestClearance) {
      bestClearance = clearance;
      best = trial;
      bestTracks = tracks;
    }
    if (clearance > 0.7) break;
  }
  people = best;
  return bestTracks;
}

// The angle at which a fraction of the oval's length has been walked from angle 0.
double angleAtLengthFraction(const PersonSpec& p, double fraction) {
  constexpr int kSteps = 4096;
  std::vector<double> length(kSteps + 1, 0.0);
  for (int i = 0; i < kSteps; ++i)
    length[i + 1] = length[i] + pathSpeed(p, 2 * kPi * (i + 0.5) / kSteps) * 2 * kPi / kSteps;
  const double wanted = (fraction - std::floor(fraction)) * length[kSteps];
  const auto it = std::lower_bound(length.begin(), length.end(), wanted);
  const int i = std::max(1, static_cast<int>(it - length.begin()));
  const double w = (wanted - length[i - 1]) / std::max(length[i] - length[i - 1], 1e-12);
  return 2 * kPi * (i - 1 + w) / kSteps;
}

std::vector<PathTrack> chooseCrowdPaths(std::vector<PersonSpec>& people, double duration, DemoRng& rng) {
  const double outerSpeed = 0.8 * rng.uniform(0.85, 1.15), innerSpeed = 0.7 * rng.uniform(0.85, 1.15);
  const double outerDirection = rng.uniform() < 0.5 ? 1.0 : -1.0;
  const double start[2] = {rng.uniform(), rng.uniform()};
  int count[2] = {0, 0};
  for (const PersonSpec& p : people) ++count[p.ring];
  int placed[2] = {0, 0};
  std::vector<PathTrack> tracks;
  for (PersonSpec& p : people) {
    p.speed = p.ring == 0 ? outerSpeed : innerSpeed;
    p.direction = p.ring == 0 ? outerDirection : -outerDirection;
    const double fraction = start[p.ring] + static_cast<double>(placed[p.ring]++) / count[p.ring];
    tracks.push_back(trackPath(p, angleAtLengthFraction(p, fraction), duration));
  }
  return tracks;
}

}  // namespace

PathTrack trackPath(const PersonSpec& p, double startAngle, double duration) {
  PathTrack track;
  track.step = 0.01;
  const int n = static_cast<int>(std::ceil(duration / track.step)) + 2;
  track.theta.resize(n);
  double theta = startAngle;
  for (int i = 0; i < n; ++i) {
    track.theta[i] = theta;
    theta += p.direction * p.speed * track.step / std::max(pathSpeed(p, theta), 1e-3);
  }
  return track;
}

PathState pathState(const PersonSpec& p, const PathTrack& track, double t) {
  const double u = std::clamp(t / track.step, 0.0, double(track.theta.size() - 2));
  const int i = static_cast<int>(u);
  const double w = u - i;
  const double theta = track.theta[i] * (1 - w) + track.theta[i + 1] * w;
  PathState s;
  s.position = pathPoint(p, theta);
  const Eigen::Vector2d d(-p.a * std::sin(theta) * p.direction, p.b * std::cos(theta) * p.direction);
  s.heading = d.normalized();
  s.distance = p.speed * t;
  return s;
}

double minimumClearance(const std::vector<PersonSpec>& people, const std::vector<PathTrack>& tracks, double duration) {
  double clearance = 1e9;
  for (double t = 0; t <= duration + 1e-9; t += 0.05)
    for (std::size_t i = 0; i < people.size(); ++i)
      for (std::size_t k = i + 1; k < people.size(); ++k)
        clearance = std::min(clearance, (pathState(people[i], tracks[i], t).position -
                                         pathState(people[k], tracks[k], t).position).norm());
  return clearance;
}

std::vector<PathTrack> choosePaths(std::vector<PersonSpec>& people, double duration, DemoRng& rng) {
  if (people.size() <= static_cast<std::size_t>(kQuarterPeople)) return chooseQuarterPaths(people, duration, rng);
  return chooseCrowdPaths(people, duration, rng);
}

}  // namespace mvreid::synthetic
