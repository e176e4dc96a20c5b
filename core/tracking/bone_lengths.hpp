#pragma once
// Bone lengths of 3D skeletons and how stable they are over a track: a person's bones do not
// change length, so their spread over a track measures the fusion's noise (the coefficient of
// variation, as Pose2Sim reports it).

#include <vector>

#include "skeleton/skeleton.hpp"

namespace mvreid {

// Per bone (skeletonBones() order) the distance between its joints; NaN where one is missing.
std::vector<double> boneLengths(const Skeleton3D& skeleton);
// Per bone the median length over the skeletons; NaN where fewer than minSamples have the bone.
std::vector<double> medianBoneLengths(const std::vector<Skeleton3D>& skeletons, int minSamples = 3);
// Per bone the coefficient of variation (sample standard deviation / mean) of its length over the
// skeletons; NaN where fewer than two have the bone.
std::vector<double> boneLengthVariation(const std::vector<Skeleton3D>& skeletons);

// The limb bones, indices into skeletonBones(): upper arm, forearm, thigh and shank, right then
// left for each.
const std::vector<int>& limbBones();

}  // namespace mvreid
