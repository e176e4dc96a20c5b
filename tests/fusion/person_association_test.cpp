#include "fusion/person_association.hpp"

#include <random>

#include <gtest/gtest.h>

#include "fusion/floor_plane.hpp"
#include "fusion/synthetic_rig.hpp"

namespace mvreid {
namespace {

using test::circleRig;
using test::noisyCandidates;
using test::projectSkeleton;
using test::standingPerson;

double meanJointDistance(const Skeleton3D& a, const Skeleton3D& b) {
  double s = 0;
  for (int j = 0; j < kJointCount; ++j) s += (a.joints[j] - b.joints[j]).norm();
  return s / kJointCount;
}

TEST(PersonAssociation, GroupsCandidatesAroundNmsSeeds) {
  const Rig rig = circleRig(1);
  std::mt19937 rng(1);
  ViewCandidates all;
  const auto a = noisyCandidates(projectSkeleton(rig.cameras[0], standingPerson({0.9, -1.2, 0})), 5, 3, 0, 0, rng);
  auto b = noisyCandidates(projectSkeleton(rig.cameras[0], standingPerson({-0.8, 1.1, 0})), 4, 3, 0, 0, rng);
  for (auto& c : b) c.score += 0.05;  // interleaved scores
  for (std::size_t i = 0; i < 5; ++i) {
    all.push_back(a[i]);
    if (i < b.size()) all.push_back(b[i]);
  }
  const auto groups = groupCandidates(all);
  ASSERT_EQ(groups.size(), 2u);
  // The seed is the best-scoring candidate: b's first (score 0.05 higher) at index 1.
  EXPECT_EQ(groups[0].seed(), 1);
  EXPECT_EQ(groups[0].members.size(), 4u);
  EXPECT_EQ(groups[1].members.size(), 5u);
  for (int m : groups[0].members) EXPECT_EQ(m % 2, 1);
}

TEST(PersonAssociation, FusesEveryPersonOfAFrameSet) {
  const Rig rig = circleRig(4, 5.0);
  const std::vector<Skeleton3D> truth = {standingPerson({1.2, 0.3, 0}), standingPerson({-1.0, 1.0, 0}, 0.9),
                                         standingPerson({0.1, -1.4, 0}, 1.1)};
  std::mt19937 rng(8);
  std::vector<ViewCandidates> cands(4);
  for (int v = 0; v < 4; ++v)
    for (std::size_t p = 0; p < truth.size(); ++p) {
      if (p == 2 && v == 3) continue;  // the third person is hidden in one view
      for (auto& c : noisyCandidates(projectSkeleton(rig.cameras[v], truth[p]), 5, 3.0, 0.1, 0.02, rng)) {
        c.score -= 0.01 * p;
        cands[v].push_back(c);
      }
    }
  FrameSetFusionOptions o;
  o.fusion.flipAware = true;
  const auto people = fuseFrameSet(rig, cands, o);
  ASSERT_EQ(people.size(), truth.size());
  std::vector<bool> found(truth.size(), false);
  for (const auto& person : people) {
    // Match to the closest true person; each must be found once and fused within a few cm.
    std::size_t best = 0;
    for (std::size_t p = 1; p < truth.size(); ++p)
      if (meanJointDistance(person.pose.skeleton, truth[p]) < meanJointDistance(person.pose.skeleton, truth[best]))
        best = p;
    EXPECT_FALSE(found[best]);
    found[best] = true;
    EXPECT_LT(meanJointDistance(person.pose.skeleton, truth[best]), 0.06);
    EXPECT_EQ(person.track.viewCount(), best == 2 ? 3 : 4) << "person " << best;
    // Chosen indices point into the full per-view lists, at candidates of this person.
    for (int v = 0; v < 4; ++v) {
      const int c = person.pose.chosen[v].index;
      if (c < 0) continue;
      EXPECT_NE(std::find(person.members[v].begin(), person.members[v].end(), c), person.members[v].end());
    }
  }
}

TEST(PersonAssociation, APersonSeenInOneViewIsNotFused) {
  const Rig rig = circleRig(3);
  std::mt19937 rng(4);
  std::vector<ViewCandidates> cands(3);
  cands[1] = noisyCandidates(projectSkeleton(rig.cameras[1], standingPerson()), 3, 2, 0, 0, rng);
  EXPECT_TRUE(fuseFrameSet(rig, cands).empty());
}

// The floor under the people (the plane of the ankles, 8 cm up here): in two of four views every
// candidate has its legs on the background; with the floor those legs are left out and the
// ankles come from the views that see them.
TEST(PersonAssociation, WithAFloorLegsOnTheBackgroundAreLeftOut) {
  const Rig rig = circleRig(4, 5.0);
  const Skeleton3D truth = standingPerson({0.3, 0.2, 0});
  std::mt19937 rng(3);
  std::vector<ViewCandidates> cands(4);
  for (int v = 0; v < 4; ++v) {
    cands[v] = noisyCandidates(projectSkeleton(rig.cameras[v], truth), 5, 2.0, 0, 0, rng);
    if (v < 2)
      for (auto& c : cands[v])
        for (Joint j : {Joint::RightKnee, Joint::RightAnkle, Joint::LeftKnee, Joint::LeftAnkle})
          c.skeleton.joints[static_cast<int>(j)] += Eigen::Vector2d(160, 70);
  }
  const auto ankleError = [&](const FusedPose& pose) {
    double worst = 0;
    for (Joint j : {Joint::RightAnkle, Joint::LeftAnkle}) {
      const int i = static_cast<int>(j);
      worst = std::max(worst, pose.skeleton.valid[i] ? (pose.skeleton.joints[i] - truth.joints[i]).norm() : INFINITY);
    }
    return worst;
  };
  FrameSetFusionOptions o;
  o.fusion.flipAware = true;
  const auto without = fuseFrameSet(rig, cands, o);
  ASSERT_EQ(without.size(), 1u);
  EXPECT_GT(ankleError(without[0].pose), 0.15);
  FloorPlane floor;
  floor.offset = -0.08;
  o.floor = floor;
  const auto with = fuseFrameSet(rig, cands, o);
  ASSERT_EQ(with.size(), 1u);
  EXPECT_LT(ankleError(with[0].pose), 0.05);
  EXPECT_LT(meanJointDistance(with[0].pose.skeleton, truth), 0.05);
}

// A person whose feet are 80 cm above the floor (detections on a poster, or put together from
// parts of others) does not stand on it: refused with the floor, fused without it.
TEST(PersonAssociation, WithAFloorAPersonWhoDoesNotStandOnItIsRefused) {
  const Rig rig = circleRig(4, 5.0);
  const std::vector<Skeleton3D> truth = {standingPerson({1.0, 0.3, 0}), standingPerson({-1.0, -0.5, 0.8})};
  std::mt19937 rng(5);
  std::vector<ViewCandidates> cands(4);
  for (int v = 0; v < 4; ++v)
    for (std::size_t p = 0; p < truth.size(); ++p)
      for (auto& c : noisyCandidates(projectSkeleton(rig.cameras[v], truth[p]), 5, 2.0, 0, 0, rng)) {
        c.score -= 0.01 * p;
        cands[v].push_back(c);
      }
  FrameSetFusionOptions o;
  EXPECT_EQ(fuseFrameSet(rig, cands, o).size(), 2u);
  FloorPlane floor;
  floor.offset = -0.08;
  o.floor = floor;
  const auto people = fuseFrameSet(rig, cands, o);
  ASSERT_EQ(people.size(), 1u);
  EXPECT_LT(meanJointDistance(people[0].pose.skeleton, truth[0]), 0.05);
  o.rejectImplausible = false;
  EXPECT_EQ(fuseFrameSet(rig, cands, o).size(), 2u);
}

// Two views agreeing on a "person" whom the two other views, which see that place, do not
// detect: with two views allowed, it is refused on a rig of four cameras unless every view that
// sees it confirms it; the person all four views see stays.
TEST(PersonAssociation, APersonOfTwoViewsThatTheOtherViewsDoNotSeeIsRefused) {
  const Rig rig = circleRig(4, 5.0);
  const std::vector<Skeleton3D> truth = {standingPerson({0.8, 0.4, 0}), standingPerson({-0.9, -0.6, 0})};
  std::mt19937 rng(11);
  std::vector<ViewCandidates> cands(4);
  for (int v = 0; v < 4; ++v)
    for (std::size_t p = 0; p < truth.size(); ++p) {
      if (p == 1 && v >= 2) continue;
      for (auto& c : noisyCandidates(projectSkeleton(rig.cameras[v], truth[p]), 5, 2.0, 0, 0, rng)) {
        c.score -= 0.01 * p;
        cands[v].push_back(c);
      }
    }
  for (int v = 2; v < 4; ++v) {  // the second person is in those views' images
    const Skeleton2D s = projectSkeleton(rig.cameras[v], truth[1]);
    for (int j = 0; j < kJointCount; ++j) {
      EXPECT_GT(s.joints[j].x(), 0);
      EXPECT_LT(s.joints[j].x(), rig.cameras[v].width);
    }
  }
  FrameSetFusionOptions o;
  o.association.minViews = 2;
  o.association.confirmBelowViews = 2;  // nobody is seen in fewer than 2 views: no confirmation
  EXPECT_EQ(fuseFrameSet(rig, cands, o).size(), 2u);
  o.association.confirmBelowViews = 0;  // automatic: 3 on this rig
  const auto people = fuseFrameSet(rig, cands, o);
  ASSERT_EQ(people.size(), 1u);
  EXPECT_LT(meanJointDistance(people[0].pose.skeleton, truth[0]), 0.05);
  // Seen in the two other views as well, it is confirmed.
  for (int v = 2; v < 4; ++v)
    for (auto& c : noisyCandidates(projectSkeleton(rig.cameras[v], truth[1]), 1, 2.0, 0, 0, rng)) {
      c.score -= 5.0;  // weak: below every candidate of the first person
      cands[v].push_back(c);
    }
  o.association.minViews = 0;
  EXPECT_EQ(fuseFrameSet(rig, cands, o).size(), 2u);
}

// A person seen in two views of four, hidden behind a nearer person in each of the two others
// (partly hidden people in a crowd): with a floor she is found as well (hiddenPairs), where two
// views alone are not enough; the same two views with nobody in front of her in the others,
// which see her place empty, give no one.
TEST(PersonAssociation, APersonOfTwoViewsHiddenInTheOthersIsFoundOnTheFloor) {
  // Cameras 5 m from her, the two that miss her at 180 and 270 degrees, the two that see her
  // in between, clear of the people in front.
  const Eigen::Vector3d her(0, 0, 0);
  Rig rig;
  for (double degrees : {45.0, 135.0, 180.0, 270.0}) {
    const double a = degrees * M_PI / 180.0;
    rig.cameras.push_back(test::lookAtCamera("cam" + std::to_string(rig.cameras.size() + 1),
                                             Eigen::Vector3d(5.0 * std::cos(a), 5.0 * std::sin(a), 2.0),
                                             Eigen::Vector3d(0, 0, 0.9), 400.0));
  }
  auto fuse = [&](const Eigen::Vector3d& front2, const Eigen::Vector3d& front3, bool hiddenPairs) {
    const std::vector<Skeleton3D> people = {standingPerson(front2), standingPerson(front3), standingPerson(her)};
    std::mt19937 rng(17);
    std::vector<ViewCandidates> cands(4);
    for (int v = 0; v < 4; ++v)
      for (std::size_t p = 0; p < people.size(); ++p) {
        if (p == 2 && v >= 2) continue;  // she is not detected in the last two views
        const Skeleton2D exact = projectSkeleton(rig.cameras[v], people[p]);
        for (int j = 0; j < kJointCount; ++j) {  // everyone is in every image
          EXPECT_GT(exact.joints[j].x(), 0);
          EXPECT_LT(exact.joints[j].x(), rig.cameras[v].width);
          EXPECT_GT(exact.joints[j].y(), 0);
          EXPECT_LT(exact.joints[j].y(), rig.cameras[v].height);
        }
        for (auto& c : noisyCandidates(exact, 5, 2.0, 0, 0, rng)) {
          c.score -= 0.01 * static_cast<double>(p);
          cands[v].push_back(c);
        }
      }
    FrameSetFusionOptions o;
    o.association.hiddenPairs = hiddenPairs;
    FloorPlane floor;
    floor.offset = -0.08;  // standingPerson's ankles
    o.floor = floor;
    return fuseFrameSet(rig, cands, o);
  };
  // Halfway to cameras 3 and 4: near enough that their views of her and of the one in front do
  // not agree.
  const Eigen::Vector3d front2 = her + 2.5 * (rig.cameras[2].centre() - her).cwiseProduct(Eigen::Vector3d(1, 1, 0)).normalized();
  const Eigen::Vector3d front3 = her + 2.5 * (rig.cameras[3].centre() - her).cwiseProduct(Eigen::Vector3d(1, 1, 0)).normalized();
  EXPECT_EQ(fuse(front2, front3, false).size(), 2u);
  const auto found = fuse(front2, front3, true);
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[2].track.viewCount(), 2);
  EXPECT_LT(meanJointDistance(found[2].pose.skeleton, standingPerson(her)), 0.05);
  // The two in front moved aside (as far from her, 60 degrees off those lines): cameras 3 and 4
  // see her place empty.
  const Eigen::AngleAxisd turn(M_PI / 3, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(fuse(turn * front2, turn * front3, true).size(), 2u);
}

}  // namespace
}  // namespace mvreid
