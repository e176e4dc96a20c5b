#pragma once
// Accuracy of 2D poses on the PARSE benchmark: its labels (labels.mat), PCK normalised by the
// larger side of the ground-truth joints' bounding box, and PCP under the endpoint rule and
// the average-endpoint rule.

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "skeleton/skeleton.hpp"

namespace mvreid {

constexpr int kParseJointCount = 14;
using ParsePose = std::array<Eigen::Vector2d, kParseJointCount>;  // PARSE joint order, 0-based pixels

// PARSE joint order: right ankle, right knee, right hip, left hip, left knee, left ankle, right
// wrist, right elbow, right shoulder, left shoulder, left elbow, left wrist, neck, head top.
const std::array<std::string, kParseJointCount>& parseJointNames();
// PARSE joint -> project joint (Joint enum index).
const std::array<int, kParseJointCount>& parseToProjectJoint();

// ptsAll (14 x 2 x N, 1-based) of labels.mat, as 0-based poses. Throws Error naming the field.
std::vector<ParsePose> readParseLabels(const std::filesystem::path& path);

ParsePose toParsePose(const Skeleton2D& skeleton);

struct ParseStick {
  std::string name;
  int a0, a1;  // first endpoint: mean of PARSE joints a0 and a1 (equal for a joint)
  int b0, b1;  // second endpoint
};
// The 10 sticks of PCP: head, torso (hip centre to shoulder centre), upper and lower arms, legs.
const std::vector<ParseStick>& parseSticks();

struct ParseAccuracy {
  int images = 0;
  std::vector<double> alphas;                 // PCK thresholds
  std::vector<std::array<double, kParseJointCount>> pck;  // per alpha, per joint, fraction
  std::vector<double> pckMean;                // per alpha
  std::vector<double> pcpEndpoint, pcpAverage;  // per stick
  double pcpEndpointMean = 0, pcpAverageMean = 0;
};

// predicted[i] may be missing (no detection): every joint and stick counts as wrong.
ParseAccuracy evaluateParse(const std::vector<const ParsePose*>& predicted, const std::vector<ParsePose>& truth,
                            const std::vector<double>& alphas = {0.1, 0.2});

}  // namespace mvreid
