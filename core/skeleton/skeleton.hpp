#pragma once
// The 14-joint skeleton of the method (Fig. 2.3), its joint groups (Table 4.1),
// the left/right mirror map and the bones.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace mvreid {

constexpr int kJointCount = 14;

enum class Joint : int {
  Head = 0,
  Neck,
  RightShoulder,
  RightElbow,
  RightWrist,
  LeftShoulder,
  LeftElbow,
  LeftWrist,
  RightHip,
  RightKnee,
  RightAnkle,
  LeftHip,
  LeftKnee,
  LeftAnkle,
};

// Joint groups of §4 (Table 4.1).
enum class JointGroup : int { Head = 0, UpperTorso, Arms, Hands, LowerTorso, Legs, Feet };
constexpr int kJointGroupCount = 7;

// snake_case names used in files ("head", "right_shoulder", ...).
std::string_view jointName(int joint);
// Human-readable names ("Head", "Right shoulder").
std::string_view jointLabel(int joint);
std::optional<int> jointFromName(std::string_view name);

JointGroup jointGroup(int joint);
std::string_view jointGroupName(JointGroup group);
// The joints of a group, in joint order.
std::vector<int> jointsOfGroup(JointGroup group);

// The same joint on the other side of the body (head and neck map to themselves).
int mirroredJoint(int joint);

// Bones as (parent, child) joint pairs, for drawing and bone-length statistics.
const std::vector<std::pair<int, int>>& skeletonBones();
// A bone's name in files: its joints' names, "right_shoulder-right_elbow".
std::string boneName(int bone);
std::optional<int> boneFromName(std::string_view name);

// Joints that the detector finds most stably (§2.3): head, neck, shoulders, hips.
const std::vector<int>& stableJoints();

// Default theta per joint group (Table 4.1) and expanded per joint.
const std::array<double, kJointGroupCount>& defaultGroupTheta();
std::array<double, kJointCount> defaultJointTheta();

template <typename T>
using PerJoint = std::array<T, kJointCount>;

// A 2D skeleton: one optional pixel position per joint, with the detector's confidence in it
// (1 unless the detector gives one, as imported OpenPose/MMPose/DeepLabCut keypoints do): the
// weight of the joint's ray in triangulation.
struct Skeleton2D {
  PerJoint<Eigen::Vector2d> joints{};
  PerJoint<bool> valid{};
  PerJoint<double> confidence = uniformConfidence();

  static constexpr PerJoint<double> uniformConfidence() {
    PerJoint<double> c{};
    for (double& x : c) x = 1.0;
    return c;
  }

  // The same skeleton with left and right exchanged.
  Skeleton2D mirrored() const;
};

struct Skeleton3D {
  PerJoint<Eigen::Vector3d> joints{};
  PerJoint<bool> valid{};
};

}  // namespace mvreid
