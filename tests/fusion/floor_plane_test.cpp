// The floor under fused people: closed-form scenes of people standing on a known plane.

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "fusion/floor_plane.hpp"
#include "util/error.hpp"
#include "synthetic_rig.hpp"

namespace mvreid {
namespace {

// standingPerson has its ankles 0.08 m above its base, along its own up axis (z).
constexpr double kAnkleHeight = 0.08;

Skeleton3D placed(const Eigen::Matrix3d& R, const Eigen::Vector3d& base, double yaw) {
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Skeleton3D s = test::standingPerson();
  for (auto& X : s.joints) X = base + R * turn * X;
  return s;
}

struct Scene {
  Eigen::Matrix3d R;        // floor frame -> world: the floor's normal is R * z
  double floorLevel = 0.0;  // the bases lie on n . X = floorLevel
  std::vector<Skeleton3D> people;
  int inlierAnkles = 0;
};

// People at random places and headings on a tilted floor; `knees` of them have one ankle the
// detector put on the knee (0.5 m up).
Scene tiltedScene(double tiltDeg, int people, int knees, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> spot(-1.0, 1.0), heading(-M_PI, M_PI);
  Scene sc;
  sc.R = Eigen::AngleAxisd(tiltDeg * M_PI / 180, Eigen::Vector3d(1, 2, 0).normalized()).toRotationMatrix();
  sc.floorLevel = -0.4;
  const Eigen::Vector3d n = sc.R * Eigen::Vector3d::UnitZ();
  for (int i = 0; i < people; ++i) {
    const Eigen::Vector3d base = sc.R * Eigen::Vector3d(spot(rng), spot(rng), 0) + sc.floorLevel * n;
    Skeleton3D s = placed(sc.R, base, heading(rng));
    if (i < knees) s.joints[static_cast<int>(Joint::LeftAnkle)] = s.joints[static_cast<int>(Joint::LeftKnee)];
    sc.inlierAnkles += i < knees ? 1 : 2;
    sc.people.push_back(s);
  }
  return sc;
}

TEST(FloorPlane, UpDirectionIsTheMeanAnkleToNeckDirection) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1, 0.5).normalized()).toRotationMatrix();
  std::vector<Skeleton3D> people;
  for (int i = 0; i < 4; ++i) people.push_back(placed(R, Eigen::Vector3d(i, -i, 0.5 * i), 0.0));
  // By hand from standingPerson: neck (0, 0, 1.5), ankles (0, -0.14, 0.08) and (0.02, 0.15, 0.08).
  const Eigen::Vector3d expected = R * Eigen::Vector3d(0 - 0.01, 0 - 0.005, 1.5 - 0.08).normalized();
  const auto up = estimateUpDirection(people);
  ASSERT_TRUE(up);
  EXPECT_LT((*up - expected).norm(), 1e-12);
  EXPECT_FALSE(estimateUpDirection({}));
}

TEST(FloorPlane, RecoversATiltedFloorFromTheAnklesWithoutKnownUp) {
  const Scene sc = tiltedScene(12.0, 8, 3, 5);
  const auto floor = estimateFloorPlane(sc.people);
  ASSERT_TRUE(floor);
  const Eigen::Vector3d n = sc.R * Eigen::Vector3d::UnitZ();
  EXPECT_LT((floor->normal - n).norm(), 1e-9);
  EXPECT_NEAR(floor->offset, -(sc.floorLevel + kAnkleHeight), 1e-9);
  EXPECT_EQ(floor->support, sc.inlierAnkles);
  // Heights above it: the head of standingPerson is 1.70 m above its base.
  for (int i = 3; i < 8; ++i) {
    EXPECT_NEAR(floor->height(sc.people[i].joints[static_cast<int>(Joint::Head)]), 1.70 - kAnkleHeight, 1e-9);
    EXPECT_NEAR(statureAbove(*floor, sc.people[i]), 1.70 - kAnkleHeight, 1e-9);
  }
}

TEST(FloorPlane, AnUpHintOffByAFewDegreesIsCorrectedByTheFit) {
  // 3 degrees of tilt over 2 m: the level band along the hint still holds every foot.
  const Scene sc = tiltedScene(3.0, 10, 4, 9);
  const auto floor = estimateFloorPlane(sc.people, Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(floor);
  EXPECT_LT((floor->normal - sc.R * Eigen::Vector3d::UnitZ()).norm(), 1e-9);
  EXPECT_EQ(floor->support, sc.inlierAnkles);
}

TEST(FloorPlane, AnklesOnOneLineKeepTheLevelPlane) {
  // One person walking straight: the ankles leave the tilt about the walking line open.
  std::vector<Skeleton3D> people;
  for (int i = 0; i < 5; ++i) {
    Skeleton3D s;
    s.joints.fill(Eigen::Vector3d::Zero());
    for (Joint j : {Joint::RightAnkle, Joint::LeftAnkle}) {
      s.joints[static_cast<int>(j)] = Eigen::Vector3d(0.4 * i + (j == Joint::LeftAnkle ? 0.2 : 0.0), 1.0, 0.1);
      s.valid[static_cast<int>(j)] = true;
    }
    people.push_back(s);
  }
  const auto floor = estimateFloorPlane(people, Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(floor);
  EXPECT_LT((floor->normal - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_NEAR(floor->offset, -0.1, 1e-12);
}

TEST(FloorPlane, WithTheWorldsUpTheFloorStaysLevelAndOnlyItsHeightIsFitted) {
  // One person on a treadmill (a 0.6 x 0.4 m patch), ankles a few centimetres up and down: fitted
  // freely the plane tilts; levelled along the world's up it is the ankles' mean height.
  std::vector<Skeleton3D> people;
  const double heights[] = {0.10, 0.06, 0.12, 0.05, 0.09, 0.13};
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    Skeleton3D s;
    s.joints.fill(Eigen::Vector3d::Zero());
    s.joints[static_cast<int>(Joint::Neck)] = Eigen::Vector3d(0.3, 0.2, 1.5);
    s.valid[static_cast<int>(Joint::Neck)] = true;
    for (int k = 0; k < 2; ++k) {
      const int j = static_cast<int>(k ? Joint::LeftAnkle : Joint::RightAnkle);
      s.joints[j] = Eigen::Vector3d(0.3 * i, 0.4 * k, heights[2 * i + k]);
      s.valid[j] = true;
      sum += heights[2 * i + k];
    }
    people.push_back(s);
  }
  const auto free = estimateFloorPlane(people, Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(free);
  EXPECT_GT(std::acos(free->normal.z()) * 180 / M_PI, 3.0);
  FloorOptions level;
  level.level = true;
  const auto floor = estimateFloorPlane(people, Eigen::Vector3d::UnitZ(), level);
  ASSERT_TRUE(floor);
  EXPECT_EQ(floor->normal, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(floor->offset, -sum / 6, 1e-12);
  EXPECT_EQ(floor->support, 6);
}

TEST(FloorPlane, WorldAxesByName) {
  EXPECT_EQ(worldAxisFromName("z"), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(worldAxisFromName("-y"), -Eigen::Vector3d::UnitY());
  EXPECT_EQ(worldAxisFromName("x"), Eigen::Vector3d::UnitX());
  for (const char* bad : {"", "-", "up", "+z", "zz", "-w"}) EXPECT_THROW(worldAxisFromName(bad, "--up"), Error) << bad;
  for (const char* name : {"x", "y", "z", "-x", "-y", "-z"}) EXPECT_EQ(worldAxisName(worldAxisFromName(name)), name);
  EXPECT_EQ(worldAxisName(Eigen::Vector3d(0.6, 0.8, 0.0)), "(0.6, 0.8, 0)");
}

TEST(FloorPlane, StandingAdultsArePlausibleFloatingOrShortPeopleAreNot) {
  const FloorPlane floor{Eigen::Vector3d::UnitZ(), -kAnkleHeight, 10};  // the ankle plane
  EXPECT_TRUE(standsPlausibly(floor, test::standingPerson()));  // 1.62 m from ankle to head
  EXPECT_TRUE(standsPlausibly(floor, test::standingPerson(Eigen::Vector3d(0, 0, 0.25))));
  EXPECT_FALSE(standsPlausibly(floor, test::standingPerson(Eigen::Vector3d(0, 0, 0.35))));  // floats
  EXPECT_FALSE(standsPlausibly(floor, test::standingPerson(Eigen::Vector3d(0, 0, -0.35))));  // sinks
  EXPECT_FALSE(standsPlausibly(floor, test::standingPerson(Eigen::Vector3d::Zero(), 0.6)));   // 0.97 m
  EXPECT_FALSE(standsPlausibly(floor, test::standingPerson(Eigen::Vector3d::Zero(), 1.5)));   // 2.43 m
  Skeleton3D noAnkles = test::standingPerson();
  noAnkles.valid[static_cast<int>(Joint::RightAnkle)] = noAnkles.valid[static_cast<int>(Joint::LeftAnkle)] = false;
  EXPECT_FALSE(standsPlausibly(floor, noAnkles));
}

TEST(FloorPlane, TooFewAnklesGiveNoFloor) {
  const Scene sc = tiltedScene(0.0, 1, 0, 1);  // two ankles
  EXPECT_FALSE(estimateFloorPlane(sc.people, Eigen::Vector3d::UnitZ()));
  EXPECT_FALSE(estimateFloorPlane({}, Eigen::Vector3d::UnitZ()));
  EXPECT_FALSE(estimateFloorPlane(sc.people, Eigen::Vector3d::Zero()));
}

}  // namespace
}  // namespace mvreid
