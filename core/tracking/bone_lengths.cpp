#include "tracking/bone_lengths.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mvreid {
namespace {

std::vector<std::vector<double>> lengthsPerBone(const std::vector<Skeleton3D>& skeletons) {
  std::vector<std::vector<double>> out(skeletonBones().size());
  for (const Skeleton3D& s : skeletons) {
    const std::vector<double> l = boneLengths(s);
    for (std::size_t b = 0; b < l.size(); ++b)
      if (std::isfinite(l[b])) out[b].push_back(l[b]);
  }
  return out;
}

int boneIndex(Joint a, Joint b) {
  const auto& bones = skeletonBones();
  for (std::size_t i = 0; i < bones.size(); ++i)
    if (bones[i] == std::pair<int, int>{static_cast<int>(a), static_cast<int>(b)}) return static_cast<int>(i);
  return -1;
}

}  // namespace

std::vector<double> boneLengths(const Skeleton3D& s) {
  std::vector<double> out;
  for (const auto& [a, b] : skeletonBones())
    out.push_back(s.valid[a] && s.valid[b] ? (s.joints[a] - s.joints[b]).norm() : std::numeric_limits<double>::quiet_NaN());
  return out;
}

std::vector<double> medianBoneLengths(const std::vector<Skeleton3D>& skeletons, int minSamples) {
  std::vector<double> out;
  for (std::vector<double>& l : lengthsPerBone(skeletons)) {
    if (l.empty() || static_cast<int>(l.size()) < minSamples) {
      out.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    std::sort(l.begin(), l.end());
    const std::size_t n = l.size();
    out.push_back(n % 2 ? l[n / 2] : 0.5 * (l[n / 2 - 1] + l[n / 2]));
  }
  return out;
}

std::vector<double> boneLengthVariation(const std::vector<Skeleton3D>& skeletons) {
  std::vector<double> out;
  for (const std::vector<double>& l : lengthsPerBone(skeletons)) {
    if (l.size() < 2) {
      out.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    double mean = 0.0;
    for (double x : l) mean += x;
    mean /= static_cast<double>(l.size());
    double ss = 0.0;
    for (double x : l) ss += (x - mean) * (x - mean);
    out.push_back(std::sqrt(ss / static_cast<double>(l.size() - 1)) / mean);
  }
  return out;
}

const std::vector<int>& limbBones() {
  static const std::vector<int> bones = {
      boneIndex(Joint::RightShoulder, Joint::RightElbow), boneIndex(Joint::LeftShoulder, Joint::LeftElbow),
      boneIndex(Joint::RightElbow, Joint::RightWrist),    boneIndex(Joint::LeftElbow, Joint::LeftWrist),
      boneIndex(Joint::RightHip, Joint::RightKnee),       boneIndex(Joint::LeftHip, Joint::LeftKnee),
      boneIndex(Joint::RightKnee, Joint::RightAnkle),     boneIndex(Joint::LeftKnee, Joint::LeftAnkle)};
  return bones;
}

}  // namespace mvreid
