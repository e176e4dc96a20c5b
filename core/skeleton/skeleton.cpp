#include "skeleton/skeleton.hpp"

#include <stdexcept>

namespace mvreid {
namespace {
constexpr std::array<std::string_view, kJointCount> kNames = {
    "head",      "neck",      "right_shoulder", "right_elbow", "right_wrist", "left_shoulder", "left_elbow",
    "left_wrist", "right_hip", "right_knee",     "right_ankle", "left_hip",    "left_knee",     "left_ankle"};
constexpr std::array<std::string_view, kJointCount> kLabels = {
    "Head",       "Neck",      "Right shoulder", "Right elbow", "Right wrist", "Left shoulder", "Left elbow",
    "Left wrist", "Right hip", "Right knee",     "Right ankle", "Left hip",    "Left knee",     "Left ankle"};
constexpr std::array<JointGroup, kJointCount> kGroups = {
    JointGroup::Head,       JointGroup::Head,  JointGroup::UpperTorso, JointGroup::Arms,      JointGroup::Hands,
    JointGroup::UpperTorso, JointGroup::Arms,  JointGroup::Hands,      JointGroup::LowerTorso, JointGroup::Legs,
    JointGroup::Feet,       JointGroup::LowerTorso, JointGroup::Legs,  JointGroup::Feet};
constexpr std::array<std::string_view, kJointGroupCount> kGroupNames = {
    "head", "upper_torso", "arms", "hands", "lower_torso", "legs", "feet"};
constexpr std::array<int, kJointCount> kMirror = {0, 1, 5, 6, 7, 2, 3, 4, 11, 12, 13, 8, 9, 10};

void checkJoint(int joint) {
  if (joint < 0 || joint >= kJointCount) throw std::out_of_range("joint index " + std::to_string(joint));
}
}  // namespace

std::string_view jointName(int joint) {
  checkJoint(joint);
  return kNames[joint];
}
std::string_view jointLabel(int joint) {
  checkJoint(joint);
  return kLabels[joint];
}
std::optional<int> jointFromName(std::string_view name) {
  for (int j = 0; j < kJointCount; ++j)
    if (kNames[j] == name) return j;
  return std::nullopt;
}
JointGroup jointGroup(int joint) {
  checkJoint(joint);
  return kGroups[joint];
}
std::string_view jointGroupName(JointGroup group) { return kGroupNames[static_cast<int>(group)]; }
std::vector<int> jointsOfGroup(JointGroup group) {
  std::vector<int> out;
  for (int j = 0; j < kJointCount; ++j)
    if (kGroups[j] == group) out.push_back(j);
  return out;
}
int mirroredJoint(int joint) {
  checkJoint(joint);
  return kMirror[joint];
}

const std::vector<std::pair<int, int>>& skeletonBones() {
  static const std::vector<std::pair<int, int>> bones = {
      {0, 1}, {1, 2}, {2, 3}, {3, 4}, {1, 5}, {5, 6}, {6, 7},
      {2, 8}, {8, 9}, {9, 10}, {5, 11}, {11, 12}, {12, 13}, {8, 11}};
  return bones;
}

std::string boneName(int bone) {
  const auto& bones = skeletonBones();
  if (bone < 0 || bone >= static_cast<int>(bones.size())) throw std::out_of_range("bone index " + std::to_string(bone));
  return std::string(kNames[bones[bone].first]) + "-" + std::string(kNames[bones[bone].second]);
}

std::optional<int> boneFromName(std::string_view name) {
  for (int b = 0; b < static_cast<int>(skeletonBones().size()); ++b)
    if (boneName(b) == name) return b;
  return std::nullopt;
}

const std::vector<int>& stableJoints() {
  static const std::vector<int> joints = {0, 1, 2, 5, 8, 11};
  return joints;
}

const std::array<double, kJointGroupCount>& defaultGroupTheta() {
  static const std::array<double, kJointGroupCount> theta = {0.9, 0.93, 0.69, 0.36, 0.81, 0.71, 0.57};
  return theta;
}

std::array<double, kJointCount> defaultJointTheta() {
  std::array<double, kJointCount> out{};
  for (int j = 0; j < kJointCount; ++j) out[j] = defaultGroupTheta()[static_cast<int>(kGroups[j])];
  return out;
}

Skeleton2D Skeleton2D::mirrored() const {
  Skeleton2D out;
  for (int j = 0; j < kJointCount; ++j) {
    out.joints[kMirror[j]] = joints[j];
    out.valid[kMirror[j]] = valid[j];
    out.confidence[kMirror[j]] = confidence[j];
  }
  return out;
}

}  // namespace mvreid
