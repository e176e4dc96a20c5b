#include "reid/signature_matching.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "reid/gallery.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

JointTheta mask01() {
  JointTheta t{};
  t[0] = 1.0;
  t[1] = 0.5;
  return t;
}

// Query T: views 0 (camera 0) and 1 (camera 1); model D: views 0 (camera 0) and 1 (camera 2).
SkeletonSignature query() {
  SkeletonSignature s;
  s.add(0, 0, 0, {0, 0});
  s.add(0, 1, 1, {3, 0});
  s.add(1, 0, 0, {0, 1});
  s.add(1, 1, 1, {0, 5});
  s.add(2, 0, 0, {100, 100});  // theta 0: masked out
  return s;
}
SkeletonSignature model() {
  SkeletonSignature s;
  s.add(0, 0, 0, {1, 0});
  s.add(0, 2, 1, {3, 1});
  s.add(1, 0, 0, {0, 4});
  s.add(1, 2, 1, {0, 6});
  s.add(2, 0, 0, {-50, 0});
  return s;
}

MatchingOptions options(MatchingStrategy s) {
  MatchingOptions o;
  o.strategy = s;
  o.distance = DistanceKind::Euclidean;
  o.theta = mask01();
  return o;
}

// Joint 0 distances (T view, D view): (0,0) 1, (0,1) sqrt(10), (1,0) 2, (1,1) 1.
// Joint 1 distances: (0,0) 3, (0,1) 5, (1,0) 1, (1,1) 1.
TEST(SignatureMatching, SpmByHand) {
  // min 1 for joint 0 and min 1 for joint 1: (1 * 1 + 0.5 * 1) / 1.5.
  EXPECT_NEAR(signatureDistance(query(), model(), options(MatchingStrategy::Spm)), 1.0, 1e-12);
  JointTheta t = mask01();
  t[1] = 0.0;
  MatchingOptions o = options(MatchingStrategy::Spm);
  o.theta = t;
  EXPECT_NEAR(signatureDistance(query(), model(), o), 1.0, 1e-12);
}

TEST(SignatureMatching, FsmByHand) {
  // Pairs: (0,0) (1 + 1.5) / 1.5, (0,1) (sqrt(10) + 2.5) / 1.5, (1,0) (2 + 0.5) / 1.5, (1,1) (1 + 0.5) / 1.5.
  EXPECT_NEAR(signatureDistance(query(), model(), options(MatchingStrategy::Fsm)), 1.0, 1e-12);
  // Only camera 0 appears on both sides: pair (0,0).
  EXPECT_NEAR(signatureDistance(query(), model(), options(MatchingStrategy::FsmSameCamera)), 2.5 / 1.5, 1e-12);
}

TEST(SignatureMatching, MissingJointsSkippedAndWeightsRenormalised) {
  SkeletonSignature d;
  d.add(0, 0, 0, {0, 2});  // joint 1 missing; distances to T: 2 and sqrt(13)
  EXPECT_NEAR(signatureDistance(query(), d, options(MatchingStrategy::Spm)), 2.0, 1e-12);
  EXPECT_NEAR(signatureDistance(query(), d, options(MatchingStrategy::Fsm)), 2.0, 1e-12);
  SkeletonSignature none;
  none.add(5, 0, 0, {1, 1});
  EXPECT_TRUE(std::isinf(signatureDistance(query(), none, options(MatchingStrategy::Spm))));
  EXPECT_TRUE(std::isinf(signatureDistance(query(), none, options(MatchingStrategy::Fsm))));
}

TEST(SignatureMatching, SameCameraFsmOnlyPairsEqualCameras) {
  // Model views on cameras 5 and 6, query on 0 and 1: nothing to pair.
  SkeletonSignature d;
  d.add(0, 5, 0, {0, 0});
  d.add(0, 6, 1, {3, 0});
  EXPECT_TRUE(std::isinf(signatureDistance(query(), d, options(MatchingStrategy::FsmSameCamera))));
  EXPECT_NEAR(signatureDistance(query(), d, options(MatchingStrategy::Fsm)), 0.0, 1e-12);
  // Camera 1 view identical to the query's camera-1 view, camera-0 view far: same-camera picks camera 1.
  SkeletonSignature e;
  e.add(0, 0, 0, {10, 10});
  e.add(0, 1, 1, {3, 0});
  e.add(1, 1, 1, {0, 5});
  EXPECT_NEAR(signatureDistance(query(), e, options(MatchingStrategy::FsmSameCamera)), 0.0, 1e-12);
  // A camera-1 query view that differs makes the same-camera distance grow even though a
  // cross-camera pair would be closer.
  SkeletonSignature f;
  f.add(0, 1, 0, {0, 0});  // equals the query's camera-0 descriptor, but seen by camera 1
  EXPECT_NEAR(signatureDistance(query(), f, options(MatchingStrategy::Fsm)), 0.0, 1e-12);
  EXPECT_NEAR(signatureDistance(query(), f, options(MatchingStrategy::FsmSameCamera)), 3.0, 1e-12);
}

TEST(SignatureMatching, BreakdownByHand) {
  // SPM: joint 0 best pair 1, joint 1 best pair 1; contributions theta_j d_j / 1.5.
  const DistanceBreakdown spm = signatureDistanceBreakdown(query(), model(), options(MatchingStrategy::Spm));
  EXPECT_NEAR(spm.total, 1.0, 1e-12);
  EXPECT_NEAR(spm.jointDistance[0], 1.0, 1e-12);
  EXPECT_NEAR(spm.jointDistance[1], 1.0, 1e-12);
  EXPECT_NEAR(spm.contribution[0], 1.0 / 1.5, 1e-12);
  EXPECT_NEAR(spm.contribution[1], 0.5 / 1.5, 1e-12);
  EXPECT_TRUE(std::isnan(spm.contribution[2]));  // theta 0
  EXPECT_TRUE(std::isnan(spm.contribution[5]));  // not described
  EXPECT_EQ(spm.queryView, -1);
  // FSM: the pair (1,1) gives the minimum (1 + 0.5 * 1) / 1.5.
  const DistanceBreakdown fsm = signatureDistanceBreakdown(query(), model(), options(MatchingStrategy::Fsm));
  EXPECT_NEAR(fsm.total, 1.0, 1e-12);
  EXPECT_EQ(fsm.queryView, 1);
  EXPECT_EQ(fsm.modelView, 1);
  EXPECT_NEAR(fsm.jointDistance[0], 1.0, 1e-12);
  EXPECT_NEAR(fsm.jointDistance[1], 1.0, 1e-12);
  EXPECT_NEAR(fsm.contribution[0], 1.0 / 1.5, 1e-12);
  EXPECT_NEAR(fsm.contribution[1], 0.5 / 1.5, 1e-12);
  // Same camera: only the pair (0,0), joint 1 at distance 3 there.
  EXPECT_NEAR(signatureDistanceBreakdown(query(), model(), options(MatchingStrategy::FsmSameCamera)).jointDistance[1], 3.0,
              1e-12);
  // Same camera: only pair (0,0), total (1 + 0.5 * 3) / 1.5.
  const DistanceBreakdown same = signatureDistanceBreakdown(query(), model(), options(MatchingStrategy::FsmSameCamera));
  EXPECT_NEAR(same.total, 2.5 / 1.5, 1e-12);
  EXPECT_NEAR(same.contribution[0] + same.contribution[1], same.total, 1e-12);
  // Nothing comparable: infinite total, no contribution.
  SkeletonSignature none;
  none.add(5, 0, 0, {1, 1});
  const DistanceBreakdown empty = signatureDistanceBreakdown(query(), none, options(MatchingStrategy::Fsm));
  EXPECT_TRUE(std::isinf(empty.total));
  for (double c : empty.contribution) EXPECT_TRUE(std::isnan(c));
}

TEST(SignatureMatching, GalleryAgreesOnHandExample) {
  Gallery g(DistanceKind::Euclidean);
  g.add(7, model(), "D");
  for (MatchingStrategy s : {MatchingStrategy::Spm, MatchingStrategy::Fsm, MatchingStrategy::FsmSameCamera}) {
    const auto d = g.distances(query(), s, mask01());
    ASSERT_EQ(d.size(), 1u);
    EXPECT_NEAR(d[0], signatureDistance(query(), model(), options(s)), 1e-6) << strategyName(s);
  }
}

TEST(SignatureMatching, ThetaParsing) {
  const JointTheta groups = parseTheta("1,0,0,0,0,0,0.5");
  EXPECT_EQ(groups[0], 1.0);
  EXPECT_EQ(groups[1], 1.0);
  EXPECT_EQ(groups[2], 0.0);
  EXPECT_EQ(groups[10], 0.5);
  EXPECT_EQ(groups[13], 0.5);
  EXPECT_EQ(parseTheta("default"), defaultJointTheta());
  EXPECT_THROW(parseTheta("1,2,3"), Error);
  EXPECT_THROW(parseTheta("0,0,0,0,0,0,0"), Error);
  EXPECT_THROW(parseTheta("1,1,1,1,1,1,nan"), Error);
  EXPECT_THROW(parseTheta("1,1,1,1,1,1,inf"), Error);
}

}  // namespace
}  // namespace mvreid
