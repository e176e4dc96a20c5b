#include "geometry/rotation.hpp"

#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "util/error.hpp"

namespace mvreid {

Eigen::Matrix3d rotationFromQuaternion(const Eigen::Vector4d& qIn, QuaternionOrder order) {
  Eigen::Vector4d q = qIn;  // as q1 q2 q3 q4 with q4 the scalar
  if (order == QuaternionOrder::WXYZ) q = Eigen::Vector4d(qIn[1], qIn[2], qIn[3], qIn[0]);
  const double n = q.norm();
  if (!(n > 1e-12) || !std::isfinite(n)) throw Error("quaternion has zero or non-finite norm");
  q /= n;
  const double q1 = q[0], q2 = q[1], q3 = q[2], q4 = q[3];
  Eigen::Matrix3d R;
  R << 1 - 2 * q2 * q2 - 2 * q3 * q3, 2 * (q1 * q2 - q3 * q4), 2 * (q1 * q3 + q2 * q4),
      2 * (q1 * q2 + q3 * q4), 1 - 2 * q1 * q1 - 2 * q3 * q3, 2 * (q2 * q3 - q1 * q4),
      2 * (q1 * q3 - q2 * q4), 2 * (q1 * q4 + q2 * q3), 1 - 2 * q1 * q1 - 2 * q2 * q2;
  return R;
}

Eigen::Vector4d quaternionFromRotation(const Eigen::Matrix3d& R, QuaternionOrder order) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1;
  if (order == QuaternionOrder::XYZW) return Eigen::Vector4d(q.x(), q.y(), q.z(), q.w());
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

Eigen::Matrix3d rotationFromRodrigues(const Eigen::Vector3d& rvec) {
  const double angle = rvec.norm();
  if (angle < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rvec / angle).toRotationMatrix();
}

Eigen::Vector3d rodriguesFromRotation(const Eigen::Matrix3d& R) {
  Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

Eigen::Matrix3d rotationX(double a) {
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return R;
}
Eigen::Matrix3d rotationY(double a) {
  Eigen::Matrix3d R;
  R << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return R;
}
Eigen::Matrix3d rotationZ(double a) {
  Eigen::Matrix3d R;
  R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return R;
}
Eigen::Matrix3d rotationFromEulerZYX(double z, double y, double x) { return rotationZ(z) * rotationY(y) * rotationX(x); }

bool isRotation(const Eigen::Matrix3d& R, double tolerance) {
  if (!R.allFinite()) return false;
  const double off = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  return off <= tolerance && std::abs(R.determinant() - 1.0) <= 3 * tolerance;
}

void checkRotation(const Eigen::Matrix3d& R, const std::string& file, const std::string& item,
                   const std::string& field, double tolerance) {
  if (!R.allFinite()) throw Error(file, item, field, "holds a value that is not finite");
  if (isRotation(R, tolerance)) return;
  const double off = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  char buf[160];
  std::snprintf(buf, sizeof buf, "is not a rotation (det = %.2f, max |R^T R - I| = %.2g, expected orthonormal with det +1)",
                R.determinant(), off);
  throw Error(file, item, field, buf);
}

Eigen::Matrix3d nearestRotation(const Eigen::Matrix3d& R) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

}  // namespace mvreid
