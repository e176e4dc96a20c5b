#include "fusion/mre_search.hpp"

#include <atomic>
#include <random>

#include <gtest/gtest.h>

#include "fusion/fused_pose.hpp"
#include "fusion/pose_fusion.hpp"
#include "fusion/synthetic_rig.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

using test::circleRig;
using test::noisyCandidates;
using test::projectSkeleton;
using test::standingPerson;

std::vector<std::vector<Skeleton2D>> randomInstance(const Rig& rig, int k, std::mt19937& rng, double sigma) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Skeleton3D truth = standingPerson(Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, 0), 0.9 + 0.2 * u(rng));
  std::vector<std::vector<Skeleton2D>> perView(rig.cameras.size());
  for (std::size_t v = 0; v < rig.cameras.size(); ++v) {
    for (const auto& c : noisyCandidates(projectSkeleton(rig.cameras[v], truth), k, sigma, 0.2, 0.1, rng)) {
      Skeleton2D s = c.skeleton;
      if (u(rng) < 0.3) s.valid[static_cast<int>(u(rng) * kJointCount)] = false;  // a missed joint
      perView[v].push_back(s);
    }
  }
  return perView;
}

TEST(MreSearch, PrunedEqualsBruteForceOnRandomInstances) {
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> views(2, 4), ks(1, 5);
  for (int trial = 0; trial < 150; ++trial) {
    Rig rig = circleRig(views(rng), 3.0 + trial % 3, 0.1 * trial);
    if (trial % 5 == 0)  // some lenses with distortion
      for (auto& c : rig.cameras) c.distortion = {-0.12, 0.03, 0.001, -0.0005, 0.0};
    const auto perView = randomInstance(rig, ks(rng), rng, 2.0 + trial % 7);
    const auto brute = searchMinimumReprojectionError(rig, perView, MreSearchMode::BruteForce);
    const auto pruned = searchMinimumReprojectionError(rig, perView, MreSearchMode::Pruned);
    ASSERT_EQ(brute.choice, pruned.choice) << "trial " << trial;
    ASSERT_NEAR(brute.objectivePx, pruned.objectivePx, 1e-9 * (1 + brute.objectivePx)) << "trial " << trial;
    EXPECT_EQ(brute.evaluated, brute.total);
    EXPECT_LE(pruned.evaluated, brute.total + brute.choice.size() * 5 * 4);
  }
}

TEST(MreSearch, PrunedEqualsBruteForceWithSixToEightViews) {
  std::mt19937 rng(4711);
  std::uniform_int_distribution<int> views(6, 8), ks(1, 3);
  for (int trial = 0; trial < 40; ++trial) {
    Rig rig = circleRig(views(rng), 3.0 + trial % 4, 0.17 * trial);
    if (trial % 4 == 0)
      for (auto& c : rig.cameras) c.distortion = {-0.1, 0.02, 0.0005, 0.0, 0.0};
    auto perView = randomInstance(rig, ks(rng), rng, 2.0 + trial % 5);
    if (trial % 3 == 0) perView[trial % perView.size()].clear();  // a view without candidates
    const auto brute = searchMinimumReprojectionError(rig, perView, MreSearchMode::BruteForce);
    const auto pruned = searchMinimumReprojectionError(rig, perView, MreSearchMode::Pruned);
    ASSERT_EQ(brute.choice, pruned.choice) << "trial " << trial;
    ASSERT_NEAR(brute.objectivePx, pruned.objectivePx, 1e-9 * (1 + brute.objectivePx)) << "trial " << trial;
  }
}

// Two threads share the space of large instances (>= 20000 tuples) and must find the same tuple,
// also when candidates repeat so that several tuples tie (brute force keeps the first of them).
TEST(MreSearch, ParallelPrunedSearchEqualsBruteForce) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 6; ++trial) {
    const Rig rig = circleRig(trial < 3 ? 5 : 6, 3.5, 0.3 * trial);
    auto perView = randomInstance(rig, trial < 3 ? 8 : 6, rng, 3.0 + trial);
    if (trial % 2 == 1)
      for (auto& view : perView) view[view.size() - 1] = view[view.size() / 2];  // a duplicate per view
    const auto brute = searchMinimumReprojectionError(rig, perView, MreSearchMode::BruteForce);
    ASSERT_GE(brute.total, 20000u);
    for (int threads : {1, 2, 3}) {
      const auto pruned = searchMinimumReprojectionError(rig, perView, MreSearchMode::Pruned, threads);
      ASSERT_EQ(brute.choice, pruned.choice) << "trial " << trial << ", " << threads << " threads";
      ASSERT_NEAR(brute.objectivePx, pruned.objectivePx, 1e-9 * (1 + brute.objectivePx)) << "trial " << trial;
      EXPECT_LT(pruned.evaluated, brute.total);
    }
  }
}

TEST(MreSearch, ObjectiveIsTheSummedReprojectionErrorOfTheTuple) {
  std::mt19937 rng(7);
  const Rig rig = circleRig(4);
  const auto perView = randomInstance(rig, 4, rng, 5.0);
  const auto r = searchMinimumReprojectionError(rig, perView, MreSearchMode::BruteForce);
  std::vector<Skeleton2D> chosen;
  for (std::size_t v = 0; v < perView.size(); ++v) chosen.push_back(perView[v][r.choice[v]]);
  const FusedPose pose = triangulateSkeletons(rig, chosen);
  EXPECT_NEAR(pose.totalErrorPx, r.objectivePx, 1e-9 * r.objectivePx);
  EXPECT_NEAR(reprojectionObjective(rig, perView, r.choice), r.objectivePx, 1e-9 * r.objectivePx);
  // Every other tuple is at least as bad (spot check against the full objective).
  std::uniform_int_distribution<int> pick(0, 3);
  for (int i = 0; i < 50; ++i) {
    std::vector<int> other(perView.size());
    for (auto& c : other) c = pick(rng);
    EXPECT_GE(reprojectionObjective(rig, perView, other), r.objectivePx - 1e-9);
  }
}

TEST(MreSearch, PrunedSearchIsExactOnLargerInstancesAndCutsTheSpace) {
  std::mt19937 rng(99);
  const Rig rig = circleRig(5);
  for (int trial = 0; trial < 3; ++trial) {
    const auto perView = randomInstance(rig, 6, rng, 4.0);
    const auto brute = searchMinimumReprojectionError(rig, perView, MreSearchMode::BruteForce);
    const auto pruned = searchMinimumReprojectionError(rig, perView, MreSearchMode::Pruned);
    EXPECT_EQ(brute.choice, pruned.choice);
    EXPECT_LT(pruned.evaluated, brute.total / 2);
  }
}

TEST(MreSearch, PixelsPerRadianBoundOfAPinholeIsTheSmallerFocalLength) {
  Camera c = test::lookAtCamera("c", Eigen::Vector3d(0, -3, 1), Eigen::Vector3d(0, 0, 1));
  c.K(0, 0) = 700;
  c.K(1, 1) = 650;
  EXPECT_NEAR(pixelsPerRadianLowerBound(c), 650.0, 1e-9);
  c.distortion = {-0.2, 0.05, 0, 0, 0};  // barrel distortion shrinks distances at the border
  const double g = pixelsPerRadianLowerBound(c);
  EXPECT_LT(g, 650.0);
  EXPECT_GT(g, 200.0);
}

// The bound is kept per intrinsics (size, K, distortion): asked again after other cameras', it
// is the same; another pose of the same lens has the same bound, another lens its own.
TEST(MreSearch, PixelsPerRadianBoundFollowsTheIntrinsics) {
  Camera c = test::lookAtCamera("c", Eigen::Vector3d(0, -3, 1), Eigen::Vector3d(0, 0, 1));
  c.distortion = {-0.2, 0.05, 0, 0, 0};
  const double g = pixelsPerRadianLowerBound(c);
  Camera wider = c;
  wider.distortion = {-0.3, 0.08, 0, 0, 0};
  const double gWider = pixelsPerRadianLowerBound(wider);
  EXPECT_LT(gWider, g);  // stronger barrel distortion: smaller stretch at the border
  Camera larger = c;
  larger.width *= 2;
  larger.height *= 2;
  EXPECT_NE(pixelsPerRadianLowerBound(larger), g);  // the border lies elsewhere
  Camera moved = test::lookAtCamera("m", Eigen::Vector3d(2, 1, 1), Eigen::Vector3d(0, 0, 1));
  moved.distortion = c.distortion;
  EXPECT_EQ(pixelsPerRadianLowerBound(moved), g);
  EXPECT_EQ(pixelsPerRadianLowerBound(c), g);
  EXPECT_EQ(pixelsPerRadianLowerBound(wider), gWider);
}

// A raised cancel flag stops every search mode, on one thread and on two, and reaches the
// search through fusePose's options, so a run's cancel interrupts a large space too.
TEST(MreSearch, CancelStopsTheSearch) {
  std::mt19937 rng(8);
  const Rig rig = circleRig(5);
  const auto perView = randomInstance(rig, 10, rng, 4.0);  // 1e5 tuples
  std::atomic<bool> cancel{true};
  EXPECT_THROW(searchMinimumReprojectionError(rig, perView, MreSearchMode::BruteForce, 1, &cancel), Cancelled);
  EXPECT_THROW(searchMinimumReprojectionError(rig, perView, MreSearchMode::Pruned, 1, &cancel), Cancelled);
  EXPECT_THROW(searchMinimumReprojectionError(rig, perView, MreSearchMode::Pruned, 2, &cancel), Cancelled);
  EXPECT_THROW(searchMinimumReprojectionError(rig, perView, MreSearchMode::Fast, 1, &cancel), Cancelled);
  EXPECT_THROW(searchMinimumReprojectionError(rig, perView, MreSearchMode::Fast, 2, &cancel), Cancelled);
  std::vector<ViewCandidates> candidates(perView.size());
  for (std::size_t v = 0; v < perView.size(); ++v)
    for (std::size_t c = 0; c < perView[v].size(); ++c)
      candidates[v].push_back({perView[v][c], 1.0 - 0.01 * static_cast<double>(c), {}, 0, {}});
  FusionOptions options;
  options.cancel = &cancel;
  EXPECT_THROW(fusePose(rig, candidates, options), Cancelled);
  // Lowered, the same search runs to the brute-force answer.
  cancel = false;
  const auto pruned = searchMinimumReprojectionError(rig, perView, MreSearchMode::Pruned, 2, &cancel);
  EXPECT_EQ(pruned.choice, searchMinimumReprojectionError(rig, perView, MreSearchMode::BruteForce).choice);
}

// The fast search against brute force on small random instances: whatever it answers, the
// lower bound it proves holds (below the true minimum), a certified answer is the brute-force
// tuple, and it finds that tuple on nearly all instances.
TEST(MreSearch, FastSearchBoundsHoldAndCertifiedAnswersAreOptimal) {
  std::mt19937 rng(515);
  std::uniform_int_distribution<int> views(2, 5), ks(2, 6);
  int same = 0, certified = 0;
  const int trials = 120;
  for (int trial = 0; trial < trials; ++trial) {
    Rig rig = circleRig(views(rng), 3.0 + trial % 3, 0.13 * trial);
    if (trial % 6 == 0)
      for (auto& c : rig.cameras) c.distortion = {-0.12, 0.03, 0.001, -0.0005, 0.0};
    const auto perView = randomInstance(rig, ks(rng), rng, 2.0 + trial % 7);
    const auto brute = searchMinimumReprojectionError(rig, perView, MreSearchMode::BruteForce);
    const auto fast = searchMinimumReprojectionError(rig, perView, MreSearchMode::Fast);
    EXPECT_EQ(fast.strategy, MreSearchMode::Fast);
    EXPECT_NEAR(reprojectionObjective(rig, perView, fast.choice), fast.objectivePx, 1e-9 * (1 + fast.objectivePx));
    EXPECT_GE(fast.objectivePx, brute.objectivePx - 1e-9 * (1 + brute.objectivePx)) << "trial " << trial;
    EXPECT_LE(fast.lowerBoundPx, brute.objectivePx + 1e-9 * (1 + brute.objectivePx)) << "trial " << trial;
    EXPECT_GE(fast.gapPx(), 0.0);
    if (fast.certified) {
      EXPECT_EQ(fast.choice, brute.choice) << "trial " << trial;
      EXPECT_EQ(fast.gapPx(), 0.0);
      ++certified;
    }
    same += fast.choice == brute.choice;
  }
  // These spaces are small enough for the certification budget to settle most of them.
  EXPECT_GE(certified, trials * 9 / 10);
  EXPECT_GE(same, trials * 98 / 100);
}

// Spaces of a million tuples, where neither the fast search's neighbourhood nor its check can
// cover the space: it must still find the exact search's tuple, having evaluated a few percent.
TEST(MreSearch, FastSearchFindsTheExactTupleInLargeSpaces) {
  std::mt19937 rng(1606);
  int same = 0;
  const int trials = 8;
  for (int trial = 0; trial < trials; ++trial) {
    const Rig rig = circleRig(6, 4.0, 0.21 * trial);
    const auto perView = randomInstance(rig, 10, rng, 4.0);
    const auto exact = searchMinimumReprojectionError(rig, perView, MreSearchMode::Pruned, 2);
    const auto fast = searchMinimumReprojectionError(rig, perView, MreSearchMode::Fast, 2);
    EXPECT_GE(fast.objectivePx, exact.objectivePx - 1e-9 * exact.objectivePx);
    EXPECT_LT(fast.evaluated, exact.total / 10);
    EXPECT_LE(fast.lowerBoundPx, exact.objectivePx);
    same += fast.choice == exact.choice;
  }
  EXPECT_GE(same, trials - 1);
}

// A person seen exactly (one candidate per view is the true projection, the others noisy,
// swapped or with outlier joints) on a rig far too large for the exact search: the fast search
// must find the exact projections, whose error is zero.
TEST(MreSearch, FastSearchFindsTheExactProjectionsOnALargeRig) {
  std::mt19937 rng(77);
  for (int views : {9, 12, 16}) {
    const Rig rig = circleRig(views, 4.0, 0.05 * views);
    const Skeleton3D truth = standingPerson(Eigen::Vector3d(0.3, -0.2, 0));
    std::vector<std::vector<Skeleton2D>> perView(views);
    std::vector<int> planted(views);
    for (int v = 0; v < views; ++v) {
      const Skeleton2D exact = projectSkeleton(rig.cameras[v], truth);
      for (const auto& c : noisyCandidates(exact, 9, 4.0, 0.2, 0.1, rng)) perView[v].push_back(c.skeleton);
      planted[v] = static_cast<int>(rng() % 10);
      perView[v].insert(perView[v].begin() + planted[v], exact);
    }
    for (int threads : {1, 2}) {
      const auto fast = searchMinimumReprojectionError(rig, perView, MreSearchMode::Fast, threads);
      EXPECT_EQ(fast.choice, planted) << views << " views";
      EXPECT_LT(fast.objectivePx, 1e-6) << views << " views";
      EXPECT_LT(fast.evaluated, fast.total / 1000);
    }
  }
}

// The fast search shares its seeds between threads and checks its answer on budgets split
// between them: nothing of its outcome may depend on the thread count.
TEST(MreSearch, FastSearchDoesNotDependOnTheThreadCount) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 4; ++trial) {
    const Rig rig = circleRig(7 + trial, 3.5, 0.4 * trial);
    const auto perView = randomInstance(rig, 6, rng, 3.0 + trial);
    const auto one = searchMinimumReprojectionError(rig, perView, MreSearchMode::Fast, 1);
    for (int threads : {2, 3}) {
      const auto more = searchMinimumReprojectionError(rig, perView, MreSearchMode::Fast, threads);
      EXPECT_EQ(one.choice, more.choice) << "trial " << trial;
      EXPECT_EQ(one.objectivePx, more.objectivePx);
      EXPECT_EQ(one.certified, more.certified);
      EXPECT_EQ(one.lowerBoundPx, more.lowerBoundPx);
    }
  }
}

TEST(MreSearch, AutoIsExactForSmallSpacesAndFastBeyond) {
  std::mt19937 rng(12);
  const Rig small = circleRig(4);
  const auto a = randomInstance(small, 5, rng, 3.0);  // 625 tuples
  const auto exact = searchMinimumReprojectionError(small, a, MreSearchMode::Auto);
  EXPECT_EQ(exact.strategy, MreSearchMode::Pruned);
  EXPECT_TRUE(exact.certified);
  EXPECT_EQ(exact.lowerBoundPx, exact.objectivePx);
  EXPECT_EQ(exact.choice, searchMinimumReprojectionError(small, a, MreSearchMode::BruteForce).choice);
  const Rig large = circleRig(9);
  const auto b = randomInstance(large, 5, rng, 3.0);  // 2e6 tuples
  ASSERT_GT(std::size_t{1953125}, kAutoExactTuples);
  EXPECT_EQ(searchMinimumReprojectionError(large, b, MreSearchMode::Auto).strategy, MreSearchMode::Fast);
}

TEST(MreSearch, SearchModesHaveNames) {
  for (MreSearchMode m : {MreSearchMode::BruteForce, MreSearchMode::Pruned, MreSearchMode::Fast, MreSearchMode::Auto})
    EXPECT_EQ(mreSearchModeFromName(mreSearchModeName(m)), m);
  EXPECT_EQ(mreSearchModeName(MreSearchMode::Pruned), "exact");
  EXPECT_EQ(mreSearchModeFromName("pruned"), MreSearchMode::Pruned);  // results of earlier versions
  try {
    mreSearchModeFromName("quick", "--search");
    ADD_FAILURE() << "accepted \"quick\"";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "--search");
    EXPECT_NE(std::string(e.what()).find("quick"), std::string::npos);
  }
}

TEST(MreSearch, WrongNumberOfViewsIsAnError) {
  const Rig rig = circleRig(3);
  EXPECT_THROW(searchMinimumReprojectionError(rig, std::vector<std::vector<Skeleton2D>>(2)), Error);
}

}  // namespace
}  // namespace mvreid
