// The demo's cameras: the classic three where they always stood, larger rigs around the room,
// every camera high on a wall and seeing the floor where the people walk.

#include "synthetic/demo_rig.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "geometry/projection.hpp"
#include "synthetic/demo_room.hpp"

namespace mvreid::synthetic {
namespace {

TEST(DemoRig, ClassicCamerasStayWhereTheyStood) {
  // The classic demo's placements (centres in metres, focal lengths in pixels at 640x480).
  const Eigen::Vector3d centres[] = {{-2.9, -2.6, 2.5}, {2.9, -2.6, 2.4}, {0.3, 2.8, 2.6}};
  const double focal[] = {480, 470, 450};
  const Rig rig = demoRig(3, 640, 480);
  ASSERT_EQ(rig.cameras.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const Camera& c = rig.cameras[i];
    EXPECT_EQ(c.id, "cam" + std::to_string(i + 1));
    EXPECT_LT((c.centre() - centres[i]).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(c.K(0, 0), focal[i]);
  }
  EXPECT_TRUE(rig.cameras[0].distortion.empty());
  EXPECT_EQ(rig.cameras[2].distortion.size(), 5u);
  EXPECT_EQ(demoRig(2, 640, 480).cameras.size(), 2u);
  EXPECT_LT((demoRig(1, 640, 480).cameras[0].centre() - centres[0]).norm(), 1e-12);
}

TEST(DemoRig, LargeRigsSurroundTheRoomAndSeeTheFloor) {
  for (int n : {4, 8, 16, kMaxDemoCameras}) {
    const Rig rig = demoRig(n, 640, 480);
    ASSERT_EQ(rig.cameras.size(), static_cast<std::size_t>(n));
    std::set<std::string> ids;
    std::vector<double> angles;
    for (const Camera& c : rig.cameras) {
      ids.insert(c.id);
      EXPECT_NEAR(c.R.determinant(), 1.0, 1e-12);
      EXPECT_LT((c.R * c.R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
      const Eigen::Vector3d centre = c.centre();
      EXPECT_LT(std::abs(centre.x()), kRoomX) << c.id;
      EXPECT_LT(std::abs(centre.y()), kRoomY) << c.id;
      EXPECT_GE(centre.z(), 2.3 - 1e-9) << c.id;
      EXPECT_LE(centre.z(), 2.7 + 1e-9) << c.id;
      // Near a wall, not in the middle of the room.
      EXPECT_GT(std::max(std::abs(centre.x()) / kRoomX, std::abs(centre.y()) / kRoomY), 0.85) << c.id;
      angles.push_back(std::atan2(centre.y(), centre.x()));
      // The middle of the floor and the floor 1 m around it are in front and inside the image.
      for (const Eigen::Vector3d& X : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0),
                                       Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -1, 0)}) {
        const auto px = projectPoint(c, X);
        ASSERT_TRUE(px) << c.id;
        EXPECT_GE(px->x(), 0) << c.id;
        EXPECT_GE(px->y(), 0) << c.id;
        EXPECT_LT(px->x(), c.width) << c.id;
        EXPECT_LT(px->y(), c.height) << c.id;
      }
    }
    EXPECT_EQ(ids.size(), rig.cameras.size());
    // Evenly around the room: no gap between neighbouring cameras much wider than 360/n degrees.
    std::sort(angles.begin(), angles.end());
    angles.push_back(angles.front() + 2 * std::numbers::pi);
    for (std::size_t i = 1; i < angles.size(); ++i) EXPECT_LT(angles[i] - angles[i - 1], 1.6 * 2 * std::numbers::pi / n);
  }
}

TEST(DemoRig, SmallerImagesKeepTheFieldOfView) {
  const Rig full = demoRig(8, 640, 480), small = demoRig(8, 320, 240);
  for (std::size_t i = 0; i < full.cameras.size(); ++i) {
    EXPECT_DOUBLE_EQ(small.cameras[i].K(0, 0), full.cameras[i].K(0, 0) / 2);
    EXPECT_EQ(small.cameras[i].width, 320);
    // The same world point lands on the same place relative to the image size.
    const Eigen::Vector3d X(0.4, -0.3, 1.0);
    const Eigen::Vector2d a = *projectPoint(full.cameras[i], X), b = *projectPoint(small.cameras[i], X);
    EXPECT_NEAR(b.x() / 320, a.x() / 640, 0.01);
    EXPECT_NEAR(b.y() / 240, a.y() / 480, 0.01);
  }
}

}  // namespace
}  // namespace mvreid::synthetic
