#include "reid/signature_matching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace mvreid {

std::string_view strategyName(MatchingStrategy strategy) {
  switch (strategy) {
    case MatchingStrategy::Spm: return "spm";
    case MatchingStrategy::Fsm: return "fsm";
    case MatchingStrategy::FsmSameCamera: return "fsm-same-camera";
  }
  return "";
}

std::optional<MatchingStrategy> parseStrategy(std::string_view name) {
  for (MatchingStrategy s : {MatchingStrategy::Spm, MatchingStrategy::Fsm, MatchingStrategy::FsmSameCamera})
    if (strategyName(s) == name) return s;
  return std::nullopt;
}

double signatureDistance(const SkeletonSignature& query, const SkeletonSignature& model,
                         const MatchingOptions& options) {
  return signatureDistanceBreakdown(query, model, options).total;
}

DistanceBreakdown signatureDistanceBreakdown(const SkeletonSignature& query, const SkeletonSignature& model,
                                             const MatchingOptions& options) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  DistanceBreakdown out;
  out.total = inf;
  out.contribution.fill(nan);
  out.jointDistance.fill(nan);
  if (options.strategy == MatchingStrategy::Spm) {
    double weight = 0;
    for (int j = 0; j < kJointCount; ++j) {
      const double theta = options.theta[static_cast<std::size_t>(j)];
      const auto& q = query.joints[static_cast<std::size_t>(j)];
      const auto& m = model.joints[static_cast<std::size_t>(j)];
      if (theta <= 0 || q.empty() || m.empty()) continue;
      double best = inf;
      for (const auto& a : q)
        for (const auto& b : m) best = std::min(best, descriptorDistance(a.values, b.values, options.distance));
      out.jointDistance[static_cast<std::size_t>(j)] = best;
      weight += theta;
    }
    if (weight <= 0) return out;
    double sum = 0;
    for (int j = 0; j < kJointCount; ++j) {
      const double d = out.jointDistance[static_cast<std::size_t>(j)];
      if (std::isnan(d)) continue;
      out.contribution[static_cast<std::size_t>(j)] = options.theta[static_cast<std::size_t>(j)] * d / weight;
      sum += options.theta[static_cast<std::size_t>(j)] * d;
    }
    out.total = sum / weight;
    return out;
  }
  // FSM: accumulate per (query view, model view) pair.
  std::map<std::pair<int, int>, std::pair<double, double>> pairs;
  for (int j = 0; j < kJointCount; ++j) {
    const double theta = options.theta[static_cast<std::size_t>(j)];
    if (theta <= 0) continue;
    for (const auto& a : query.joints[static_cast<std::size_t>(j)]) {
      for (const auto& b : model.joints[static_cast<std::size_t>(j)]) {
        if (options.strategy == MatchingStrategy::FsmSameCamera && a.camera != b.camera) continue;
        auto& acc = pairs[{a.view, b.view}];
        acc.first += theta * descriptorDistance(a.values, b.values, options.distance);
        acc.second += theta;
      }
    }
  }
  const std::pair<int, int>* chosen = nullptr;
  double weight = 0;
  for (const auto& [key, acc] : pairs)
    if (acc.second > 0 && acc.first / acc.second < out.total) {
      out.total = acc.first / acc.second;
      chosen = &key;
      weight = acc.second;
    }
  if (!chosen) return out;
  out.queryView = chosen->first;
  out.modelView = chosen->second;
  // The chosen pair's joints again (one descriptor per joint and view).
  for (int j = 0; j < kJointCount; ++j) {
    const double theta = options.theta[static_cast<std::size_t>(j)];
    if (theta <= 0) continue;
    for (const auto& a : query.joints[static_cast<std::size_t>(j)]) {
      if (a.view != out.queryView) continue;
      for (const auto& b : model.joints[static_cast<std::size_t>(j)]) {
        if (b.view != out.modelView) continue;
        const double d = descriptorDistance(a.values, b.values, options.distance);
        auto& jd = out.jointDistance[static_cast<std::size_t>(j)];
        auto& jc = out.contribution[static_cast<std::size_t>(j)];
        jd = std::isnan(jd) ? d : jd + d;
        jc = (std::isnan(jc) ? 0.0 : jc) + theta * d / weight;
      }
    }
  }
  return out;
}

}  // namespace mvreid
