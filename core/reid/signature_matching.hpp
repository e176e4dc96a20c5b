#pragma once
// Matching of two Skeleton-based Person Signatures (§3.3.1), the reference form used by
// tests and small jobs; Gallery (gallery.hpp) computes the same distances fast.
//
// Skeleton Parts Matching (eq. 3.10): d = sum_j theta_j min_{h,m} d(SPS_jh(T), SPS_jm(D)),
// the minimum over every pair of the joint's descriptors of query T and model D.
// Full Skeleton Matching (eq. 3.11): d = min_{h,m} sum_j theta_j d(SPS_jh(T), SPS_jm(D)),
// h and m whole views (one image each); FsmSameCamera only pairs views of equal cameras.
// Missing descriptors are skipped: the sum runs over the joints present on both sides and
// is divided by the sum of their theta (a theta-weighted mean, so signatures that share
// fewer joints remain comparable). Nothing comparable gives +infinity.

#include <string>
#include <optional>
#include <string_view>

#include "features/descriptor.hpp"
#include "reid/skeleton_signature.hpp"

namespace mvreid {

enum class MatchingStrategy { Spm, Fsm, FsmSameCamera };

std::string_view strategyName(MatchingStrategy strategy);  // "spm", "fsm", "fsm-same-camera"
std::optional<MatchingStrategy> parseStrategy(std::string_view name);

struct MatchingOptions {
  MatchingStrategy strategy = MatchingStrategy::Spm;
  DistanceKind distance = DistanceKind::Correlation;
  JointTheta theta = defaultJointTheta();
};

double signatureDistance(const SkeletonSignature& query, const SkeletonSignature& model,
                         const MatchingOptions& options);

// The same distance split per joint: total = the sum of `contribution` over the joints that
// were compared (theta_j d_j / sum of the compared theta), `jointDistance` the d_j itself
// (SPM: the best descriptor pair of the joint; FSM: the joint's distance in the chosen view
// pair). Joints not compared hold NaN in both.
struct DistanceBreakdown {
  double total = 0.0;  // +infinity when nothing is comparable
  PerJoint<double> contribution{};
  PerJoint<double> jointDistance{};
  int queryView = -1, modelView = -1;  // FSM: the view pair of the minimum (-1 for SPM)
};

DistanceBreakdown signatureDistanceBreakdown(const SkeletonSignature& query, const SkeletonSignature& model,
                                             const MatchingOptions& options);

}  // namespace mvreid
