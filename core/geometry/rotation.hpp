#pragma once
// Rotation formalisms of §2.1.1 and their conversions to rotation matrices.

#include <string>

#include <Eigen/Core>

namespace mvreid {

// Quaternion given as x,y,z,w (scalar last, as OpenPTrack and ROS write it) or
// w,x,y,z (scalar first, as Eigen's constructor and many papers write it).
enum class QuaternionOrder { XYZW, WXYZ };

// Eq. 2.7 with q1..q3 the vector part and q4 the scalar; the quaternion is normalised first.
Eigen::Matrix3d rotationFromQuaternion(const Eigen::Vector4d& q, QuaternionOrder order);
// The unit quaternion of R with non-negative scalar part, in the requested order.
Eigen::Vector4d quaternionFromRotation(const Eigen::Matrix3d& R, QuaternionOrder order);

// Rodrigues vector (axis * angle, radians) <-> R.
Eigen::Matrix3d rotationFromRodrigues(const Eigen::Vector3d& rvec);
Eigen::Vector3d rodriguesFromRotation(const Eigen::Matrix3d& R);

// Basic rotations (eqs. 2.4-2.6) and the product R = Rz(z) Ry(y) Rx(x).
Eigen::Matrix3d rotationX(double radians);
Eigen::Matrix3d rotationY(double radians);
Eigen::Matrix3d rotationZ(double radians);
Eigen::Matrix3d rotationFromEulerZYX(double z, double y, double x);

// Throws Error(context..., "R is not a rotation (...)") unless R is orthonormal with det +1
// within `tolerance` (max abs entry of R^T R - I).
void checkRotation(const Eigen::Matrix3d& R, const std::string& file, const std::string& item,
                   const std::string& field, double tolerance = 1e-4);
bool isRotation(const Eigen::Matrix3d& R, double tolerance = 1e-4);

// The nearest rotation (SVD projection), for matrices that are rotations up to rounding.
Eigen::Matrix3d nearestRotation(const Eigen::Matrix3d& R);

}  // namespace mvreid
