#include "detection/simulated_detector.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace mvreid {
namespace {

// A truth whose left and right sides differ, so a swap is detectable.
Skeleton2D truthSkeleton() {
  Skeleton2D s;
  for (int j = 0; j < kJointCount; ++j) {
    s.joints[j] = Eigen::Vector2d(100.0 + 7.0 * j, 50.0 + 13.0 * j);
    s.valid[j] = true;
  }
  return s;
}

bool sameJoints(const Skeleton2D& a, const Skeleton2D& b) {
  for (int j = 0; j < kJointCount; ++j)
    if (a.valid[j] != b.valid[j] || (a.valid[j] && (a.joints[j] - b.joints[j]).norm() > 1e-9)) return false;
  return true;
}

TEST(SimulatedDetector, DeterministicPerSeedAndStream) {
  SimulatedDetectorOptions o;
  const auto a = simulateCandidates(truthSkeleton(), o, 42);
  const auto b = simulateCandidates(truthSkeleton(), o, 42);
  ASSERT_EQ(a.size(), static_cast<std::size_t>(o.k));
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(sameJoints(a[i].skeleton, b[i].skeleton));
    EXPECT_EQ(a[i].score, b[i].score);
  }
  const auto c = simulateCandidates(truthSkeleton(), o, 43);
  o.seed = 2;
  const auto d = simulateCandidates(truthSkeleton(), o, 42);
  EXPECT_FALSE(sameJoints(a[0].skeleton, c[0].skeleton));
  EXPECT_FALSE(sameJoints(a[0].skeleton, d[0].skeleton));
  EXPECT_STREQ(kSimulatedDetectorName, "simulated");
  EXPECT_EQ(simulatedDetectorOptionsToJson(o)["detector"], "simulated");
}

TEST(SimulatedDetector, ScoresDecrease) {
  SimulatedDetectorOptions o;
  o.k = 15;
  const auto c = simulateCandidates(truthSkeleton(), o, 1);
  for (std::size_t i = 1; i < c.size(); ++i) EXPECT_LT(c[i].score, c[i - 1].score);
  EXPECT_TRUE(c[0].parts.empty());
}

TEST(SimulatedDetector, NoiseHasTheConfiguredSpread) {
  SimulatedDetectorOptions o;
  o.k = 400;
  o.noisePixels = 5.0;
  o.swapProbability = 0;
  o.outlierProbability = 0;
  const Skeleton2D truth = truthSkeleton();
  const auto c = simulateCandidates(truth, o, 7);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (const auto& cand : c)
    for (int j = 0; j < kJointCount; ++j) {
      const Eigen::Vector2d d = cand.skeleton.joints[j] - truth.joints[j];
      for (double v : {d.x(), d.y()}) {
        sum += v;
        sum2 += v * v;
        ++n;
      }
    }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.2);
  EXPECT_NEAR(sd, 5.0, 0.2);
}

TEST(SimulatedDetector, SwapAndOutlierRates) {
  SimulatedDetectorOptions o;
  o.k = 3000;
  o.noisePixels = 0;
  o.swapProbability = 0.3;
  o.outlierProbability = 0;
  const Skeleton2D truth = truthSkeleton();
  const Skeleton2D mirrored = truth.mirrored();
  int swapped = 0;
  for (const auto& cand : simulateCandidates(truth, o, 3)) {
    if (sameJoints(cand.skeleton, mirrored)) {
      ++swapped;
    } else {
      EXPECT_TRUE(sameJoints(cand.skeleton, truth));
    }
  }
  EXPECT_NEAR(swapped / 3000.0, 0.3, 0.03);

  o.swapProbability = 0;
  o.outlierProbability = 0.1;
  o.outlierPixels = 60;
  o.k = 1000;
  int outliers = 0;
  for (const auto& cand : simulateCandidates(truth, o, 4))
    for (int j = 0; j < kJointCount; ++j) {
      const double d = (cand.skeleton.joints[j] - truth.joints[j]).norm();
      if (d > 1e-9) {
        ++outliers;
        EXPECT_GE(d, 30.0 - 1e-9);
        EXPECT_LE(d, 60.0 + 1e-9);
      }
    }
  EXPECT_NEAR(outliers / (1000.0 * kJointCount), 0.1, 0.015);
}

TEST(SimulatedDetector, InvalidJointsStayInvalid) {
  Skeleton2D truth = truthSkeleton();
  truth.valid[3] = false;
  for (const auto& c : simulateCandidates(truth, {}, 9)) {
    if (c.skeleton.valid[3]) {
      // Only a swap may move validity to the mirrored joint.
      EXPECT_FALSE(c.skeleton.valid[mirroredJoint(3)]);
    } else {
      EXPECT_FALSE(c.skeleton.valid[3]);
    }
  }
}

TEST(SimulatedDetector, ViewCandidatesFromAnnotationsAreOrderIndependent) {
  Annotations truth;
  for (const std::string person : {"p1", "p2"})
    for (int f = 0; f < 2; ++f)
      for (int j = 0; j < kJointCount; ++j)
        setJoint(truth, f, "cam1", person, j, {10.0 * j + (person == "p2" ? 300 : 0), 5.0 * j + f, Visibility::Visible});
  SimulatedDetectorOptions o;
  o.k = 5;
  const auto later = simulateViewCandidates(truth, 1, "cam1", o);
  const auto first = simulateViewCandidates(truth, 0, "cam1", o);
  const auto laterAgain = simulateViewCandidates(truth, 1, "cam1", o);
  ASSERT_EQ(later.size(), 10u);
  for (std::size_t i = 0; i < later.size(); ++i) EXPECT_TRUE(sameJoints(later[i].skeleton, laterAgain[i].skeleton));
  for (std::size_t i = 1; i < first.size(); ++i) EXPECT_LE(first[i].score, first[i - 1].score);
  const auto byPerson = simulateViewCandidatesByPerson(truth, 0, "cam1", o);
  ASSERT_EQ(byPerson.size(), 2u);
  EXPECT_EQ(byPerson[1].person, "p2");
  // Candidates of p2 stay around p2 (x >= 300 - noise).
  for (const auto& c : byPerson[1].candidates) EXPECT_GT(c.skeleton.joints[0].x(), 200.0);
  EXPECT_TRUE(simulateViewCandidates(truth, 0, "camX", o).empty());
}

}  // namespace
}  // namespace mvreid
