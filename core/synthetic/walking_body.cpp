#include "synthetic/walking_body.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace mvreid::synthetic {
namespace {

constexpr double kPi = std::numbers::pi;
double deg(double d) { return d * kPi / 180.0; }

}  // namespace

Body walkingBody(const PersonSpec& p, const PathState& s) {
  const double H = p.height;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d f(s.heading.x(), s.heading.y(), 0.0);
  const Eigen::Vector3d left = up.cross(f);
  const Eigen::Vector3d right = -left;
  const double phase = 2 * kPi * s.distance / (0.74 * H);  // one stride = two steps

  const double thigh = 0.245 * H, shank = 0.245 * H, ankleHeight = 0.04 * H;
  const double hipHalf = 0.062 * H, shoulderHalf = 0.118 * H;
  const double upperArm = 0.17 * H, forearm = 0.155 * H;

  Body body;
  PerJoint<Eigen::Vector3d>& J = body.skeleton.joints;
  const Eigen::Vector3d ground(s.position.x(), s.position.y(), 0.0);
  const Eigen::Vector3d pelvis = ground + up * (ankleHeight + thigh + shank);

  auto leg = [&](int hip, int knee, int ankle, double side, double legPhase) {
    const double flex = deg(22) * std::sin(legPhase);                                  // hip flexion
    const double kneeFlex = deg(6) + deg(48) * std::pow(std::max(0.0, std::cos(legPhase)), 2);  // swing
    J[hip] = pelvis + right * (side * hipHalf);
    const Eigen::Vector3d d1 = -up * std::cos(flex) + f * std::sin(flex);
    const Eigen::Vector3d d2 = -up * std::cos(flex - kneeFlex) + f * std::sin(flex - kneeFlex);
    J[knee] = J[hip] + d1 * thigh;
    J[ankle] = J[knee] + d2 * shank;
  };
  leg(int(Joint::RightHip), int(Joint::RightKnee), int(Joint::RightAnkle), 1.0, phase);
  leg(int(Joint::LeftHip), int(Joint::LeftKnee), int(Joint::LeftAnkle), -1.0, phase + kPi);
  // The lower foot stands on the floor: lift or lower the whole body (the gait's vertical bob).
  const double lowest = std::min(J[int(Joint::RightAnkle)].z(), J[int(Joint::LeftAnkle)].z());
  const double lift = ankleHeight - lowest;
  for (int j : {int(Joint::RightHip), int(Joint::RightKnee), int(Joint::RightAnkle), int(Joint::LeftHip),
                int(Joint::LeftKnee), int(Joint::LeftAnkle)})
    J[j].z() += lift;
  const Eigen::Vector3d spineBase = pelvis + up * lift;
  const Eigen::Vector3d chest = spineBase + up * (0.815 - 0.53) * H + f * 0.01 * H;  // slight forward lean

  J[int(Joint::Neck)] = chest + up * 0.045 * H;
  J[int(Joint::Head)] = J[int(Joint::Neck)] + up * 0.14 * H + f * 0.005 * H;
  body.headRadius = 0.066 * H;
  body.headCentre = J[int(Joint::Neck)] + up * 0.074 * H + f * 0.01 * H;

  auto arm = [&](int shoulder, int elbow, int wrist, double side, double swing, Eigen::Vector3d& handEnd) {
    J[shoulder] = chest + right * (side * shoulderHalf);
    const double bend = deg(12) + deg(25) * std::max(0.0, swing / deg(20));
    const Eigen::Vector3d out = right * side * std::sin(deg(7));
    const Eigen::Vector3d d1 = (-up * std::cos(swing) + f * std::sin(swing) + out).normalized();
    const Eigen::Vector3d d2 = (-up * std::cos(swing + bend) + f * std::sin(swing + bend) + out * 0.5).normalized();
    J[elbow] = J[shoulder] + d1 * upperArm;
    J[wrist] = J[elbow] + d2 * forearm;
    handEnd = J[wrist] + d2 * 0.075 * H;
  };
  // Arms swing against the legs.
  arm(int(Joint::RightShoulder), int(Joint::RightElbow), int(Joint::RightWrist), 1.0, -deg(20) * std::sin(phase),
      body.rightHandEnd);
  arm(int(Joint::LeftShoulder), int(Joint::LeftElbow), int(Joint::LeftWrist), -1.0, deg(20) * std::sin(phase),
      body.leftHandEnd);

  body.rightToe = J[int(Joint::RightAnkle)] + f * 0.11 * H - up * 0.025 * H;
  body.leftToe = J[int(Joint::LeftAnkle)] + f * 0.11 * H - up * 0.025 * H;
  body.forward = f;
  body.up = up;
  body.right = right;
  body.skeleton.valid.fill(true);
  return body;
}

}  // namespace mvreid::synthetic
