// Finding a rig from people on the synthetic demo: from the intrinsics and the exact 2D ground
// truth, the five-point pairs, the spanning tree and the bundle adjustment give the demo's rig in
// its first camera's world, and the people's height (measured here on the 3D ground truth) its
// scale, to 1e-6 without any gauge; missing input is an error that says what is missing.

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "calibration_refinement/rig_from_people.hpp"
#include "skeleton/skeleton.hpp"
#include "calibration_refinement/refinement_fixture.hpp"
#include "support/test_support.hpp"
#include "synthetic/synthetic_demo.hpp"
#include "util/error.hpp"
#include "util/median.hpp"

namespace mvreid {
namespace {

const DemoScene& scene() { return test::refinementDemo(); }

// The median of the heights (as PeopleScale defines them) of the people the tracks measure (head,
// neck, both hips, a leg's knee and ankle each seen in two views), taken on the 3D ground truth.
double truthHeight(const std::vector<JointTrack>& tracks) {
  std::vector<std::string> ids;  // person index -> id, in the annotations' order
  for (const PersonAnnotation& a : scene().annotations.items)
    if (std::find(ids.begin(), ids.end(), a.person) == ids.end()) ids.push_back(a.person);
  std::set<std::tuple<int, int, int>> seen;
  for (const JointTrack& t : tracks) seen.insert({t.frameset, t.person, t.joint});
  auto J = [](Joint j) { return static_cast<std::size_t>(j); };
  std::vector<double> h;
  for (const PersonPose3D& p : scene().truth.poses) {
    const int person = static_cast<int>(std::find(ids.begin(), ids.end(), p.person) - ids.begin());
    auto has = [&](Joint j) { return seen.count({p.frameset, person, static_cast<int>(j)}) > 0; };
    if (!has(Joint::Head) || !has(Joint::Neck) || !has(Joint::RightHip) || !has(Joint::LeftHip)) continue;
    const auto& s = p.skeleton.joints;
    std::vector<double> legs;
    if (has(Joint::RightKnee) && has(Joint::RightAnkle))
      legs.push_back((s[J(Joint::RightHip)] - s[J(Joint::RightKnee)]).norm() + (s[J(Joint::RightKnee)] - s[J(Joint::RightAnkle)]).norm());
    if (has(Joint::LeftKnee) && has(Joint::LeftAnkle))
      legs.push_back((s[J(Joint::LeftHip)] - s[J(Joint::LeftKnee)]).norm() + (s[J(Joint::LeftKnee)] - s[J(Joint::LeftAnkle)]).norm());
    if (legs.empty()) continue;
    const Eigen::Vector3d mid = 0.5 * (s[J(Joint::RightHip)] + s[J(Joint::LeftHip)]);
    double leg = 0;
    for (double l : legs) leg += l / static_cast<double>(legs.size());
    h.push_back((s[J(Joint::Head)] - s[J(Joint::Neck)]).norm() + (s[J(Joint::Neck)] - mid).norm() + leg);
  }
  return median(h);
}

Rig intrinsicsOnly() {
  Rig rig = scene().dataset.rig;
  for (Camera& c : rig.cameras) {
    c.R = Eigen::Matrix3d::Identity();
    c.t = Eigen::Vector3d::Zero();
  }
  return rig;
}

std::vector<JointTrack> demoTracks() { return jointTracksFromAnnotations(scene().annotations, scene().dataset.rig); }

TEST(RigFromPeople, SyntheticDemoRigFoundFromIntrinsicsAndThePeoplesHeight) {
  RigFromPeopleOptions o;
  o.scale.personHeight = truthHeight(demoTracks());
  const RigFromPeople r = rigFromPeople(intrinsicsOnly(), demoTracks(), o);
  const Rig truth = toCameraWorld(scene().dataset.rig, 0);
  for (std::size_t c = 0; c < truth.cameras.size(); ++c) {
    EXPECT_LT((r.rig.cameras[c].centre() - truth.cameras[c].centre()).norm(), 1e-6) << truth.cameras[c].id;
    EXPECT_LT(Eigen::AngleAxisd(r.rig.cameras[c].R * truth.cameras[c].R.transpose()).angle(), 1e-6) << truth.cameras[c].id;
  }
  EXPECT_EQ(r.rig.world, WorldFrame::FirstCamera);
  ASSERT_EQ(r.pairs.size(), 3u);
  int tree = 0;
  for (const CameraPairReport& p : r.pairs) {
    EXPECT_GT(p.inliers, 100);
    EXPECT_EQ(p.inliers, p.correspondences);  // exact data: every correspondence fits
    tree += p.tree;
  }
  EXPECT_EQ(tree, 2);
  EXPECT_EQ(r.order.front(), 0u);
  EXPECT_NEAR(r.measured.median, *o.scale.personHeight, 1e-9);
  EXPECT_LT(r.refinement.after.p90Px, 1e-5);
}

TEST(RigFromPeople, ScaleFromABoneLength) {
  const auto bone = boneFromName("right_knee-right_ankle");
  ASSERT_TRUE(bone);
  // Every person's right shin, as the ground truth has it: the median of the people the tracks
  // see it of is the median of all of them only if they see it of everyone.
  std::set<std::pair<int, int>> knees, ankles;
  for (const JointTrack& t : demoTracks()) {
    if (t.joint == static_cast<int>(Joint::RightKnee)) knees.insert({t.frameset, t.person});
    if (t.joint == static_cast<int>(Joint::RightAnkle)) ankles.insert({t.frameset, t.person});
  }
  ASSERT_EQ(knees, ankles);
  ASSERT_EQ(knees.size(), scene().truth.poses.size());
  std::vector<double> lengths;
  for (const PersonPose3D& p : scene().truth.poses)
    lengths.push_back((p.skeleton.joints[static_cast<std::size_t>(Joint::RightKnee)] -
                       p.skeleton.joints[static_cast<std::size_t>(Joint::RightAnkle)]).norm());
  RigFromPeopleOptions o;
  o.scale.bone = *bone;
  o.scale.boneLength = median(lengths);
  const RigFromPeople r = rigFromPeople(intrinsicsOnly(), demoTracks(), o);
  const Rig truth = toCameraWorld(scene().dataset.rig, 0);
  for (std::size_t c = 1; c < truth.cameras.size(); ++c)
    EXPECT_LT((r.rig.cameras[c].centre() - truth.cameras[c].centre()).norm(), 1e-6);
}

TEST(RigFromPeople, WithoutAScaleItIsAnErrorBeforeAnyWork) {
  RigFromPeopleOptions o;
  const std::string e = test::errorText([&] { rigFromPeople(intrinsicsOnly(), demoTracks(), o); });
  EXPECT_NE(e.find("person-height"), std::string::npos) << e;
  EXPECT_NE(e.find("no scale of its own"), std::string::npos) << e;
}

TEST(RigFromPeople, ACameraSharingTooLittleCannotBePlaced) {
  std::vector<JointTrack> tracks = demoTracks();
  int kept = 0;
  for (JointTrack& t : tracks) std::erase_if(t.views, [&](const Observation& v) { return v.camera == 2 && ++kept > 20; });
  RigFromPeopleOptions o;
  o.scale.personHeight = 1.6;
  const std::string e = test::errorText([&] { rigFromPeople(intrinsicsOnly(), tracks, o); });
  EXPECT_NE(e.find("camera \"" + scene().dataset.rig.cameras[2].id + "\""), std::string::npos) << e;
  EXPECT_NE(e.find("cannot be placed: too few shared observations"), std::string::npos) << e;
}

TEST(RigFromPeople, AScaleThatCannotBeFixed) {
  // Nobody's head is seen: no person's height.
  std::vector<JointTrack> tracks = demoTracks();
  std::erase_if(tracks, [](const JointTrack& t) { return t.joint == static_cast<int>(Joint::Head); });
  RigFromPeopleOptions o;
  o.scale.personHeight = 1.6;
  const std::string e = test::errorText([&] { rigFromPeople(intrinsicsOnly(), tracks, o); });
  EXPECT_NE(e.find("a scale that cannot be fixed"), std::string::npos) << e;
}

}  // namespace
}  // namespace mvreid
