#include "geometry/rotation.hpp"

#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>

#include "util/error.hpp"

using namespace mvreid;

TEST(Rotation, QuaternionFormulaMatchesEigenForBothOrders) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1);
  for (int i = 0; i < 200; ++i) {
    Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));  // w, x, y, z
    q.normalize();
    const Eigen::Matrix3d expected = q.toRotationMatrix();
    EXPECT_LT((rotationFromQuaternion({q.x(), q.y(), q.z(), q.w()}, QuaternionOrder::XYZW) - expected).norm(), 1e-12);
    EXPECT_LT((rotationFromQuaternion({q.w(), q.x(), q.y(), q.z()}, QuaternionOrder::WXYZ) - expected).norm(), 1e-12);
    const Eigen::Vector4d back = quaternionFromRotation(expected, QuaternionOrder::XYZW);
    EXPECT_LT((rotationFromQuaternion(back, QuaternionOrder::XYZW) - expected).norm(), 1e-12);
    EXPECT_GE(back[3], 0.0);
  }
}

TEST(Rotation, QuaternionIsNormalisedFirstAndZeroRejected) {
  const Eigen::Matrix3d R = rotationFromQuaternion({0, 0, 2 * std::sin(0.25), 2 * std::cos(0.25)}, QuaternionOrder::XYZW);
  EXPECT_LT((R - rotationZ(0.5)).norm(), 1e-12);
  EXPECT_THROW(rotationFromQuaternion(Eigen::Vector4d::Zero(), QuaternionOrder::XYZW), Error);
}

TEST(Rotation, RodriguesMatchesOpenCv) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d r(u(rng), u(rng), u(rng));
    cv::Mat rv = (cv::Mat_<double>(3, 1) << r.x(), r.y(), r.z()), Rcv;
    cv::Rodrigues(rv, Rcv);
    const Eigen::Matrix3d R = rotationFromRodrigues(r);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(R(a, b), Rcv.at<double>(a, b), 1e-12);
    EXPECT_LT((rotationFromRodrigues(rodriguesFromRotation(R)) - R).norm(), 1e-10);
  }
  EXPECT_LT((rotationFromRodrigues(Eigen::Vector3d::Zero()) - Eigen::Matrix3d::Identity()).norm(), 0.0 + 1e-15);
}

TEST(Rotation, EulerProductIsRzRyRx) {
  const double z = 0.3, y = -0.7, x = 1.1;
  const Eigen::Matrix3d expected =
      (Eigen::AngleAxisd(z, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(y, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(x, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  EXPECT_LT((rotationFromEulerZYX(z, y, x) - expected).norm(), 1e-12);
  // Eq. 2.4: a rotation about x by 90 degrees takes y to z.
  EXPECT_LT((rotationX(M_PI / 2) * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
}

TEST(Rotation, CheckRejectsReflectionsAndScaledMatrices) {
  EXPECT_NO_THROW(checkRotation(rotationFromEulerZYX(0.1, 0.2, 0.3), "f", "camera \"a\"", "R"));
  Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity();
  reflection(2, 2) = -1;
  try {
    checkRotation(reflection, "cal.yaml", "camera \"cam2\"", "R");
    FAIL() << "reflection accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cal.yaml: camera \"cam2\": R: is not a rotation (det = -1.00"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(checkRotation(2.0 * Eigen::Matrix3d::Identity(), "f", "", "R"), Error);
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(0, 1) = std::nan("");
  EXPECT_THROW(checkRotation(nan, "f", "", "R"), Error);
  EXPECT_TRUE(isRotation(nearestRotation(rotationZ(0.4) + 1e-3 * Eigen::Matrix3d::Ones())));
}
