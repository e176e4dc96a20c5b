// Following fused people over frame-sets, on synthetic walkers seen by a synthetic rig: the truth
// is the walkers' own skeletons. Two people whose paths cross keep their identities; a person
// missing for a few frame-sets keeps the track and is filled in where they walked; a longer
// absence or a jump beyond the gate starts a new track; filtering and the bone prior bring the
// skeletons nearer the truth without moving them off their observations.

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "../fusion/synthetic_rig.hpp"
#include "facing/facing_decision.hpp"
#include "fusion/fused_pose.hpp"
#include "fusion/fusion_result.hpp"
#include "fusion/fusion_result_io.hpp"
#include "tracking/bone_lengths.hpp"
#include "tracking/gap_filling.hpp"
#include "tracking/people_tracking.hpp"
#include "tracking/person_tracker.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

constexpr double kRate = 10.0;  // frame-sets per second

// A walker: standing pose (synthetic_rig's) facing its direction of motion, at start + v t.
struct Walker {
  Eigen::Vector3d start, velocity;
  double scale = 1.0;
  Skeleton3D at(double t) const {
    const Skeleton3D s = test::standingPerson(Eigen::Vector3d::Zero(), scale);
    const double heading = std::atan2(velocity.y(), velocity.x());
    const Eigen::Matrix3d R = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Skeleton3D out = s;
    for (int j = 0; j < kJointCount; ++j) out.joints[j] = start + velocity * t + R * s.joints[j];
    return out;
  }
};

// One fused person from the walker's projections with Gaussian pixel noise, as fusion makes it.
FusedPersonRecord observe(const Rig& rig, const Skeleton3D& truth, double sigmaPx, std::mt19937& rng) {
  std::vector<Skeleton2D> observed;
  for (const Camera& cam : rig.cameras) observed.push_back(test::jitter(test::projectSkeleton(cam, truth), sigmaPx, rng));
  FusedPersonRecord r;
  r.pose = triangulateSkeletons(rig, observed, {});
  r.bestDetection.assign(rig.cameras.size(), std::nullopt);
  r.sourcePerson.assign(rig.cameras.size(), "");
  return r;
}

// A run's results over `frames` frame-sets: per frame-set the walkers present (present(w, i)),
// in an order that changes from one frame-set to the next. truthOf[frameset][person] = walker.
struct Scene {
  Rig rig = test::circleRig(4, 5.0);
  FusionResults results;
  std::map<int, std::vector<int>> truthOf;
};

Scene makeScene(const std::vector<Walker>& walkers, int frames, double sigmaPx,
                const std::function<bool(int, int)>& present = [](int, int) { return true; }) {
  Scene s;
  std::mt19937 rng(7);
  for (const Camera& c : s.rig.cameras) s.results.cameras.push_back(c.id);
  for (int i = 0; i < frames; ++i) {
    FrameSetFusionRecord f;
    f.frameset = i;
    f.timestamp = i / kRate;
    std::vector<int> order(walkers.size());
    std::iota(order.begin(), order.end(), 0);
    if (i % 2) std::reverse(order.begin(), order.end());
    for (int w : order) {
      if (!present(w, i)) continue;
      FusedPersonRecord p = observe(s.rig, walkers[w].at(i / kRate), sigmaPx, rng);
      p.person = static_cast<int>(f.people.size());
      f.people.push_back(std::move(p));
      s.truthOf[i].push_back(w);
    }
    s.results.framesets.push_back(std::move(f));
  }
  s.results.complete = true;
  return s;
}

TrackingOptions tracking() {
  TrackingOptions o;
  o.enabled = true;
  return o;
}

double meanJointError(const Skeleton3D& a, const Skeleton3D& b) {
  double sum = 0;
  int n = 0;
  for (int j = 0; j < kJointCount; ++j)
    if (a.valid[j] && b.valid[j]) sum += (a.joints[j] - b.joints[j]).norm(), ++n;
  return n ? sum / n : INFINITY;
}

TEST(MinimumCostAssignment, MatchesTheBestPermutationFoundByEnumeration) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int trial = 0; trial < 50; ++trial) {
    const int rows = 1 + trial % 4, cols = 1 + (trial / 4) % 4;
    std::vector<std::vector<double>> cost(rows, std::vector<double>(cols));
    for (auto& row : cost)
      for (double& c : row) c = u(rng) < 1.5 ? INFINITY : u(rng);  // some pairs out of the gate
    // Enumeration: every injective partial map from rows to columns, the most pairs first, then
    // the cheapest (the assignment never leaves a pair unmatched that could be matched).
    std::vector<int> best(rows, -1), current(rows, -1);
    int bestPairs = -1;
    double bestCost = INFINITY;
    std::function<void(int, std::vector<bool>&, int, double)> search = [&](int r, std::vector<bool>& used, int pairs,
                                                                           double total) {
      if (r == rows) {
        if (pairs > bestPairs || (pairs == bestPairs && total < bestCost - 1e-12))
          bestPairs = pairs, bestCost = total, best = current;
        return;
      }
      current[r] = -1;
      search(r + 1, used, pairs, total);
      for (int c = 0; c < cols; ++c)
        if (!used[c] && std::isfinite(cost[r][c])) {
          used[c] = true;
          current[r] = c;
          search(r + 1, used, pairs + 1, total + cost[r][c]);
          used[c] = false;
          current[r] = -1;
        }
    };
    std::vector<bool> used(cols, false);
    search(0, used, 0, 0.0);
    const std::vector<int> got = minimumCostAssignment(cost);
    int pairs = 0;
    double total = 0;
    std::vector<bool> taken(cols, false);
    for (int r = 0; r < rows; ++r) {
      if (got[r] < 0) continue;
      ASSERT_TRUE(std::isfinite(cost[r][got[r]])) << "trial " << trial;
      ASSERT_FALSE(taken[got[r]]) << "trial " << trial;
      taken[got[r]] = true;
      ++pairs, total += cost[r][got[r]];
    }
    EXPECT_EQ(pairs, bestPairs) << "trial " << trial;
    EXPECT_NEAR(total, bestCost, 1e-9) << "trial " << trial;
  }
}

TEST(PersonTracker, CrossingPeopleKeepTheirIdentities) {
  // Two walkers on an X: 1.1 m/s each, their paths 0.1 m apart where they cross at t = 1.5 s.
  const std::vector<Walker> walkers = {{{-1.5, -0.75, 0}, {1.0, 0.5, 0}}, {{-1.5, 0.85, 0}, {1.0, -0.5, 0}}};
  PersonTracker tracker(tracking());
  std::map<int, int> walkerOfTrack;
  for (int i = 0; i < 30; ++i) {
    std::vector<Skeleton3D> people;
    std::vector<int> truth = {0, 1};
    if (i % 3 == 0) std::swap(truth[0], truth[1]);
    for (int w : truth) people.push_back(walkers[w].at(i / kRate));
    const std::vector<int> ids = tracker.update(i, i / kRate, people);
    ASSERT_EQ(ids.size(), 2u);
    EXPECT_NE(ids[0], ids[1]);
    for (int k = 0; k < 2; ++k) {
      const auto [it, added] = walkerOfTrack.emplace(ids[k], truth[k]);
      EXPECT_EQ(it->second, truth[k]) << "frame-set " << i << ": track " << ids[k] << " changed person";
    }
  }
  EXPECT_EQ(tracker.trackCount(), 2);
}

TEST(PersonTracker, AJumpBeyondTheGateStartsANewTrack) {
  TrackingOptions o = tracking();
  PersonTracker tracker(o);
  const Walker w{{0, 0, 0}, {1.0, 0, 0}};
  EXPECT_EQ(tracker.update(0, 0.0, {w.at(0.0)}), std::vector<int>{0});
  EXPECT_EQ(tracker.update(1, 0.1, {w.at(0.1)}), std::vector<int>{0});
  // 3 m away a tenth of a second later: farther than the gate plus the fastest motion allows.
  Skeleton3D far = w.at(0.2);
  for (auto& j : far.joints) j.y() += 3.0;
  EXPECT_EQ(tracker.update(2, 0.2, {far}), std::vector<int>{1});
}

TEST(PeopleTracking, CrossingWalkersGetOneTrackEachInTheResults) {
  const std::vector<Walker> walkers = {{{-1.5, -0.75, 0}, {1.0, 0.5, 0}}, {{-1.5, 0.85, 0}, {1.0, -0.5, 0}}};
  Scene s = makeScene(walkers, 30, 1.0);
  trackPeople(s.results, s.rig, tracking());
  ASSERT_EQ(s.results.tracks.size(), 2u);
  std::map<int, int> walkerOfTrack;
  for (const auto& f : s.results.framesets)
    for (std::size_t p = 0; p < f.people.size(); ++p) {
      ASSERT_TRUE(f.people[p].track);
      const auto [it, added] = walkerOfTrack.emplace(*f.people[p].track, s.truthOf[f.frameset][p]);
      EXPECT_EQ(it->second, s.truthOf[f.frameset][p]) << "frame-set " << f.frameset;
    }
  for (const TrackRecord& t : s.results.tracks) {
    EXPECT_EQ(t.firstFrameset, 0);
    EXPECT_EQ(t.lastFrameset, 29);
    EXPECT_EQ(t.framesets, 30);
    EXPECT_EQ(t.filled, 0);
  }
}

TEST(PeopleTracking, ShortGapsAreBridgedAndFilledWhereThePersonWalked) {
  const std::vector<Walker> walkers = {{{-2.0, 0.5, 0}, {1.2, 0, 0}}, {{2.0, -0.5, 0}, {-1.0, 0.2, 0}}};
  // Walker 0 unseen in frame-sets 10-13 (4 of them), walker 1 in 20-22.
  Scene s = makeScene(walkers, 30, 0.5, [](int w, int i) { return w == 0 ? (i < 10 || i > 13) : (i < 20 || i > 22); });
  TrackingOptions o = tracking();
  o.maxGap = 5;
  trackPeople(s.results, s.rig, o);
  ASSERT_EQ(s.results.tracks.size(), 2u);
  int filled = 0;
  for (const auto& f : s.results.framesets) {
    ASSERT_EQ(f.people.size(), 2u) << "frame-set " << f.frameset;
    for (std::size_t p = 0; p < f.people.size(); ++p) {
      const FusedPersonRecord& person = f.people[p];
      if (!person.filled) continue;
      ++filled;
      // Which walker: the one missing here. A straight walk is continued exactly by the cubic
      // fill between the known frame-sets; the fused neighbours' noise is all that remains.
      const int w = (f.frameset >= 10 && f.frameset <= 13) ? 0 : 1;
      EXPECT_LT(meanJointError(person.pose.skeleton, walkers[w].at(f.frameset / kRate)), 0.02)
          << "frame-set " << f.frameset;
      EXPECT_EQ(person.pose.usedViewCount(), 0);  // a filling has no observations
      for (int j = 0; j < kJointCount; ++j) EXPECT_TRUE(person.interpolated[j]);
    }
  }
  EXPECT_EQ(filled, 7);
  for (const TrackRecord& t : s.results.tracks) EXPECT_EQ(t.framesets, 30);
}

TEST(PeopleTracking, AGapLongerThanTheLimitStartsANewTrackAndIsNotFilled) {
  const std::vector<Walker> walkers = {{{-2.0, 0.0, 0}, {0.8, 0, 0}}};
  Scene s = makeScene(walkers, 30, 0.5, [](int, int i) { return i < 10 || i > 17; });  // 8 missing
  TrackingOptions o = tracking();
  o.maxGap = 5;
  trackPeople(s.results, s.rig, o);
  ASSERT_EQ(s.results.tracks.size(), 2u);
  for (const auto& f : s.results.framesets) {
    for (const auto& p : f.people) {
      EXPECT_FALSE(p.filled);
      EXPECT_EQ(*p.track, f.frameset < 10 ? 0 : 1);
    }
  }
}

TEST(PeopleTracking, ButterworthAndTheBonePriorBringSkeletonsNearerTheTruth) {
  // One walker, 3 px of detection noise (3 cm at the rig's 5 m) at 10 frame-sets per second: the joints jitter, the
  // bones change length. Filtering (2 Hz: walking's motion is below it) and the prior must
  // reduce both without taking the skeleton off its observations.
  const std::vector<Walker> walkers = {{{-2.0, 0.3, 0}, {0.9, -0.1, 0}, 0.95}};
  const Scene noisy = makeScene(walkers, 40, 3.0);
  const auto truthError = [&](const FusionResults& r) {
    double sum = 0;
    for (const auto& f : r.framesets) sum += meanJointError(f.people.at(0).pose.skeleton, walkers[0].at(f.frameset / kRate));
    return sum / r.framesets.size();
  };
  const double fusedError = truthError(noisy.results);

  TrackingOptions o = tracking();
  o.filter = TemporalFilter::Butterworth;
  o.cutoffHz = 2.0;
  FusionResults filtered = noisy.results;
  trackPeople(filtered, noisy.rig, o);
  ASSERT_EQ(filtered.tracks.size(), 1u);
  const TrackRecord& ft = filtered.tracks[0];
  EXPECT_LT(truthError(filtered), 0.8 * fusedError);

  o.bonePrior = true;
  FusionResults prior = noisy.results;
  trackPeople(prior, noisy.rig, o);
  const TrackRecord& pt = prior.tracks[0];
  EXPECT_LT(truthError(prior), 0.8 * fusedError);
  for (int b : limbBones()) {
    EXPECT_LT(ft.boneCvTracked[b], ft.boneCvFused[b]) << boneName(b);
    EXPECT_LT(pt.boneCvTracked[b], 0.5 * pt.boneCvFused[b]) << boneName(b);
    EXPECT_LT(pt.boneCvTracked[b], 0.02) << boneName(b);
    // The median over the track is the true length within the noise.
    const auto [a, c] = skeletonBones()[b];
    const Skeleton3D truth = walkers[0].at(0);
    EXPECT_NEAR(pt.boneLengths[b], (truth.joints[a] - truth.joints[c]).norm(), 0.02) << boneName(b);
  }
  // The skeletons stay on their observations: smoothing removes noise the detections share
  // with nothing, so the reprojection error grows a little but stays of the noise's size.
  EXPECT_LT(pt.reprojectionTrackedPx, 1.5 * pt.reprojectionFusedPx);
  EXPECT_LT(ft.reprojectionTrackedPx, 1.5 * ft.reprojectionFusedPx);
}

TEST(PeopleTracking, TheBonePriorIsSoftAndOnlyTheObservationsMoveTheJoints) {
  // Exact observations: the prior lengths are the true ones, so the skeleton must not move.
  const std::vector<Walker> walkers = {{{-1.0, 0.0, 0}, {1.0, 0, 0}}};
  Scene s = makeScene(walkers, 12, 0.0);
  TrackingOptions o = tracking();
  o.bonePrior = true;
  trackPeople(s.results, s.rig, o);
  for (const auto& f : s.results.framesets)
    EXPECT_LT(meanJointError(f.people.at(0).pose.skeleton, walkers[0].at(f.frameset / kRate)), 1e-6);
}

TEST(PeopleTracking, TrackedResultsGoThroughTheFileAndTrackingAgainReplacesFillings) {
  const std::vector<Walker> walkers = {{{-2.0, 0.0, 0}, {1.0, 0, 0}}};
  Scene s = makeScene(walkers, 20, 0.5, [](int, int i) { return i != 7 && i != 8; });
  TrackingOptions o = tracking();
  o.filter = TemporalFilter::OneEuro;
  trackPeople(s.results, s.rig, o);
  const FusionResults back = fusionResultsFromJson(fusionResultsToJson(s.results), "tracked.json");
  ASSERT_EQ(back.tracks.size(), 1u);
  EXPECT_EQ(back.tracks[0].filled, 2);
  EXPECT_EQ(back.tracking.at("filter"), "one-euro");
  ASSERT_EQ(back.framesets[7].people.size(), 1u);
  EXPECT_TRUE(back.framesets[7].people[0].filled);
  EXPECT_EQ(back.framesets[7].people[0].track, 0);
  EXPECT_TRUE(back.framesets[7].people[0].interpolated[0]);
  for (std::size_t b = 0; b < skeletonBones().size(); ++b)
    EXPECT_NEAR(back.tracks[0].boneLengths[b], s.results.tracks[0].boneLengths[b], 1e-9);

  // Tracked again (as the studio or a second run might): the fillings are not tracked as people.
  FusionResults again = back;
  trackPeople(again, s.rig, o);
  EXPECT_EQ(again.tracks.size(), 1u);
  EXPECT_EQ(again.tracks[0].filled, 2);
  EXPECT_EQ(again.framesets[7].people.size(), 1u);

  // A file from before tracking: no track fields, and it reads as untracked.
  Json old = fusionResultsToJson(makeScene(walkers, 3, 0.5).results);
  ASSERT_FALSE(old.contains("tracking"));
  const FusionResults plain = fusionResultsFromJson(old, "old.json");
  EXPECT_TRUE(plain.tracking.is_null());
  EXPECT_FALSE(plain.framesets[0].people[0].track);
}

TEST(PeopleTracking, ConsistentFacingUndoesFlippedSidesAndOnlyThose) {
  // A walker going straight along +x faces +x throughout; fusion exchanged left and right in
  // frame-sets 4 and 5 (a flip-aware tie).
  Scene s = makeScene({{{-1.5, 0, 0}, {1.0, 0, 0}}}, 12, 0.5);
  for (int f : {4, 5}) s.results.framesets[f].people[0].pose = mirroredFusedPose(s.results.framesets[f].people[0].pose);
  const Walker walker{{-1.5, 0, 0}, {1.0, 0, 0}};
  FusionResults plain = s.results;
  trackPeople(plain, s.rig, tracking());
  ASSERT_EQ(plain.tracks.size(), 1u);  // a mirrored person is still the person
  EXPECT_GT(meanJointError(plain.framesets[4].people[0].pose.skeleton, walker.at(0.4)), 0.1);
  TrackingOptions o = tracking();
  o.consistentFacing = true;
  trackPeople(s.results, s.rig, o);
  ASSERT_EQ(s.results.tracks.size(), 1u);
  for (const auto& f : s.results.framesets) {
    ASSERT_EQ(f.people.size(), 1u);
    EXPECT_LT(meanJointError(f.people[0].pose.skeleton, walker.at(f.frameset / kRate)), 0.02) << "frame-set " << f.frameset;
    // Mirrored back with its views: the skeleton still lies on what the views saw.
    EXPECT_LT(f.people[0].pose.meanErrorPx(), 2.0) << "frame-set " << f.frameset;
  }
  EXPECT_EQ(s.results.tracking["consistent_facing"], true);
  EXPECT_EQ(s.results.tracking["facing_window_s"], 1.0);
  EXPECT_EQ(plain.tracking["consistent_facing"], false);
}

TEST(TrackingOptions, BadValuesNameTheirField) {
  const auto field = [](const TrackingOptions& o) {
    try {
      checkTrackingOptions(o);
    } catch (const Error& e) {
      return e.field();
    }
    return std::string();
  };
  TrackingOptions o = tracking();
  EXPECT_EQ(field(o), "");
  o.maxGap = -1;
  EXPECT_EQ(field(o), "max_gap");
  o = tracking();
  o.cutoffHz = -2;
  EXPECT_EQ(field(o), "cutoff_hz");
  o = tracking();
  o.gateMetres = NAN;
  EXPECT_EQ(field(o), "gate_m");
  o = tracking();
  o.oneEuro.beta = -1;
  EXPECT_EQ(field(o), "beta");
  o = TrackingOptions{};
  o.filter = TemporalFilter::Butterworth;
  EXPECT_EQ(field(o), "filter");  // filtering needs tracking
  o = TrackingOptions{};
  o.consistentFacing = true;
  EXPECT_EQ(field(o), "consistent_facing");
  o = tracking();
  o.facingWindowSeconds = 0.0;
  EXPECT_EQ(field(o), "facing_window_s");
  // A cut-off at half the frame-set rate or above cannot be filtered at that rate.
  o = tracking();
  o.filter = TemporalFilter::Butterworth;
  o.cutoffHz = 6.0;
  Scene s = makeScene({{{0, 0, 0}, {1, 0, 0}}}, 5, 0.5);  // 10 frame-sets per second
  try {
    trackPeople(s.results, s.rig, o);
    ADD_FAILURE() << "expected an error for a 6 Hz cut-off at 10 Hz";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "cutoff_hz");
  }
  EXPECT_TRUE(s.results.tracks.empty());  // nothing changed
  EXPECT_FALSE(s.results.framesets[0].people[0].track);
}

TEST(GapFilling, ContinuesStraightMotionAndLeavesLongGapsAndEnds) {
  std::vector<std::optional<Eigen::Vector3d>> x(12);
  for (int i = 0; i < 12; ++i) x[i] = Eigen::Vector3d(0.1 * i, 1.0, -0.05 * i);
  x[0].reset();   // an end: stays empty
  for (int i = 3; i <= 5; ++i) x[i].reset();  // 3 missing: filled
  for (int i = 7; i <= 10; ++i) x[i].reset();  // 4 missing: too long for maxGap 3
  const std::vector<bool> filled = fillGaps(x, 3);
  EXPECT_FALSE(x[0]);
  for (int i = 3; i <= 5; ++i) {
    ASSERT_TRUE(x[i] && filled[i]);
    EXPECT_LT((*x[i] - Eigen::Vector3d(0.1 * i, 1.0, -0.05 * i)).norm(), 1e-12);
  }
  for (int i = 7; i <= 10; ++i) EXPECT_FALSE(x[i] || filled[i]);
  EXPECT_FALSE(filled[2] || filled[6] || filled[11]);
}

TEST(BoneLengths, VariationIsTheSampleCoefficientOfVariation) {
  std::vector<Skeleton3D> track;
  for (const double s : {0.9, 1.0, 1.1}) track.push_back(test::standingPerson(Eigen::Vector3d::Zero(), s));
  const std::vector<double> cv = boneLengthVariation(track), median = medianBoneLengths(track);
  const Skeleton3D one = test::standingPerson();
  for (std::size_t b = 0; b < skeletonBones().size(); ++b) {
    // Lengths L (0.9, 1, 1.1): mean L, sample standard deviation 0.1 L.
    EXPECT_NEAR(cv[b], 0.1, 1e-12);
    const auto [a, c] = skeletonBones()[b];
    EXPECT_NEAR(median[b], (one.joints[a] - one.joints[c]).norm(), 1e-12);
  }
  EXPECT_EQ(limbBones().size(), 8u);
  for (int b : limbBones()) EXPECT_GE(b, 0);
}

TEST(PeopleTracking, TheDirectionOfTravelPutsMirroredWalkersRight) {
  // Two walkers at 1 m/s and 0.5 m/s, fused with left and right exchanged in every frame-set
  // but the 4th and 5th: the skeleton then faces backwards. With motion as evidence every
  // frame-set faces its direction of travel; without it nothing changes.
  const std::vector<Walker> walkers = {{{-1.5, -1.0, 0}, {1.0, 0.0, 0}}, {{1.0, 1.0, 0}, {0.0, -0.5, 0}}};
  Scene s = makeScene(walkers, 20, 1.0);
  for (auto& f : s.results.framesets)
    if (f.frameset != 4 && f.frameset != 5)
      for (auto& p : f.people) p.pose = mirroredFusedPose(p.pose);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const auto facesTravel = [&](const FrameSetFusionRecord& f, std::size_t p) {
    const Eigen::Vector3d v = walkers[static_cast<std::size_t>(s.truthOf[f.frameset][p])].velocity.normalized();
    return facingDirection(f.people[p].pose.skeleton, up)->dot(v) > 0.9;
  };
  FusionResults plain = s.results;
  trackPeople(plain, s.rig, tracking());
  int forwards = 0;
  for (const auto& f : plain.framesets)
    for (std::size_t p = 0; p < f.people.size(); ++p) forwards += facesTravel(f, p);
  EXPECT_EQ(forwards, 4);  // frame-sets 4 and 5, two people each
  FusionResults moving = s.results;
  moving.up = up;
  trackPeople(moving, s.rig, tracking(), facingOptionsFromName("motion"));
  for (const auto& f : moving.framesets)
    for (std::size_t p = 0; p < f.people.size(); ++p) {
      EXPECT_TRUE(facesTravel(f, p)) << "frame-set " << f.frameset << " person " << p;
      ASSERT_TRUE(f.people[p].facing);
      EXPECT_EQ(f.people[p].facing->swapped, f.frameset != 4 && f.frameset != 5) << "frame-set " << f.frameset;
      ASSERT_FALSE(f.people[p].facing->evidence.empty());
      EXPECT_EQ(f.people[p].facing->evidence.back().cue, FacingCue::Motion);
      EXPECT_GT(f.people[p].facing->confidence, 0.7);
    }
}

}  // namespace
}  // namespace mvreid
