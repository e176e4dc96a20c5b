// Where the demo's people walk: at their speed along their ovals, clear of one another, a crowd
// evenly spaced along its two ovals.

#include "synthetic/walking_paths.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "util/error.hpp"

namespace mvreid::synthetic {
namespace {

TEST(WalkingPaths, WalkAtTheirSpeedAlongTheOval) {
  for (int count : {4, 10}) {
    std::vector<PersonSpec> people = demoPeople(count);
    DemoRng rng(7);
    const double duration = 9.5;
    const std::vector<PathTrack> tracks = choosePaths(people, duration, rng);
    ASSERT_EQ(tracks.size(), people.size());
    for (std::size_t i = 0; i < people.size(); ++i) {
      const PersonSpec& p = people[i];
      EXPECT_GT(p.speed, 0.5);
      EXPECT_LT(p.speed, 1.1);
      for (double t = 0; t < duration; t += 0.77) {
        const PathState a = pathState(p, tracks[i], t), b = pathState(p, tracks[i], t + 0.02);
        EXPECT_NEAR((b.position - a.position).norm() / 0.02, p.speed, 0.03 * p.speed) << p.id << " t " << t;
        // On the ellipse, heading along the motion.
        const Eigen::Vector2d q = a.position - p.centre;
        EXPECT_NEAR(std::pow(q.x() / p.a, 2) + std::pow(q.y() / p.b, 2), 1.0, 1e-9);
        EXPECT_GT(a.heading.dot((b.position - a.position).normalized()), 0.99);
        EXPECT_DOUBLE_EQ(a.distance, p.speed * t);
      }
    }
  }
}

TEST(WalkingPaths, NobodyWalksThroughAnybody) {
  for (int count : {4, 6, 10, kMaxDemoPeople}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      std::vector<PersonSpec> people = demoPeople(count);
      DemoRng rng(seed);
      const std::vector<PathTrack> tracks = choosePaths(people, 9.5, rng);
      EXPECT_GT(minimumClearance(people, tracks, 9.5), 0.55) << count << " people, seed " << seed;
    }
  }
}

TEST(WalkingPaths, ACrowdIsEvenlySpacedOnTwoOvalsWalkedInOppositeDirections) {
  std::vector<PersonSpec> people = demoPeople(10);
  DemoRng rng(1);
  const std::vector<PathTrack> tracks = choosePaths(people, 5.0, rng);
  std::vector<std::size_t> ring[2];
  for (std::size_t i = 0; i < people.size(); ++i) ring[people[i].ring].push_back(i);
  ASSERT_FALSE(ring[0].empty());
  ASSERT_FALSE(ring[1].empty());
  EXPECT_GT(ring[0].size(), ring[1].size());  // the outer oval is longer
  EXPECT_EQ(people[ring[0][0]].direction, -people[ring[1][0]].direction);
  for (const auto& members : ring) {
    // Arc length between neighbours along the oval, by fine sampling of the walked positions.
    const PersonSpec& p = people[members[0]];
    double perimeter = 0;
    for (int k = 0; k < 20000; ++k) {
      const double t0 = 2 * M_PI * k / 20000, t1 = 2 * M_PI * (k + 1) / 20000;
      perimeter += std::hypot(p.a * (std::cos(t1) - std::cos(t0)), p.b * (std::sin(t1) - std::sin(t0)));
    }
    const double spacing = perimeter / static_cast<double>(members.size());
    for (std::size_t m : members) {
      // Each person's nearest neighbour on the oval is a chord of about one spacing away.
      double nearest = 1e9;
      for (std::size_t o : members)
        if (o != m)
          nearest = std::min(nearest, (pathState(people[m], tracks[m], 2.0).position -
                                       pathState(people[o], tracks[o], 2.0).position).norm());
      if (members.size() > 1) {
        EXPECT_LT(nearest, spacing * 1.02);
        EXPECT_GT(nearest, spacing * 0.6);
      }
    }
  }
}

TEST(WalkingPaths, RefusesImpossibleCrowds) {
  EXPECT_THROW(demoPeople(0), Error);
  EXPECT_THROW(demoPeople(kMaxDemoPeople + 1), Error);
  EXPECT_EQ(demoPeople(kMaxDemoPeople).size(), static_cast<std::size_t>(kMaxDemoPeople));
}

}  // namespace
}  // namespace mvreid::synthetic
