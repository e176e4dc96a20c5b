// Facing over a track against closed-form cases: tracks whose labelling was flipped in known
// frame-sets, with and without evidence of each frame-set's own facing.

#include "tracking/facing_continuity.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "util/error.hpp"


namespace mvreid {
namespace {

Eigen::Vector3d heading(double a) { return {std::cos(a), std::sin(a), 0.0}; }

TEST(FacingFlips, FlippedFrameSetsOfASteadyTurnAreFoundAndATurnRoundIsKept) {
  // 10 frame-sets per second, the person turning at 45 degrees per second; frame-sets 3, 4
  // and 11 came out with the sides exchanged, 7 has no facing.
  std::vector<std::optional<Eigen::Vector3d>> facing;
  std::vector<double> times;
  for (int i = 0; i < 20; ++i) {
    times.push_back(i / 10.0);
    const double a = M_PI / 4 * times.back();
    facing.push_back((i == 3 || i == 4 || i == 11) ? -heading(a) : heading(a));
  }
  facing[7].reset();
  std::vector<bool> expected(20, false);
  expected[3] = expected[4] = expected[11] = true;
  EXPECT_EQ(facingFlips(facing, times, 1.0), expected);
  // A person turning round in 2 s, nothing flipped: frame-sets within the window face nearly
  // the same way, so none is flipped although the first and the last face opposite ways.
  facing.clear();
  for (int i = 0; i < 20; ++i) facing.push_back(heading(M_PI * i / 19.0));
  EXPECT_EQ(facingFlips(facing, times, 0.5), std::vector<bool>(20, false));
  // Sparse frame-sets of a fast turn, 100 degrees apart: neither agreement nor disagreement.
  facing.clear();
  times.clear();
  for (int i = 0; i < 6; ++i) {
    facing.push_back(heading(i * 100.0 * M_PI / 180.0));
    times.push_back(0.5 * i);
  }
  EXPECT_EQ(facingFlips(facing, times, 0.5), std::vector<bool>(6, false));
  // The labelling most frame-sets have stays: 3 of 5 face +x, the other 2 are flipped.
  facing = {heading(0), -heading(0), heading(0), -heading(0), heading(0)};
  EXPECT_EQ(facingFlips(facing, {0, 0.1, 0.2, 0.3, 0.4}, 1.0), std::vector<bool>({false, true, false, true, false}));
}

TEST(FacingFlips, EvidenceOfAFrameSetOutweighsItsNeighbours) {
  // Three frame-sets, the last two with their sides exchanged: on their own the first, which both
  // neighbours contradict, is flipped. With strong evidence (log-odds) that the first is as fused
  // and some that the second is mirrored, the second and then the third are flipped instead.
  const std::vector<std::optional<Eigen::Vector3d>> facing = {heading(0), -heading(0), -heading(0)};
  const std::vector<double> times = {0, 0.5, 1.0};
  EXPECT_EQ(facingFlips(facing, times, 2.0), (std::vector<bool>{true, false, false}));
  EXPECT_EQ(facingFlips(facing, times, 2.0, {3.0, -0.5, 0.0}), (std::vector<bool>{false, true, true}));
  EXPECT_THROW(facingFlips(facing, times, 2.0, {1.0}), Error);
}

}  // namespace
}  // namespace mvreid
