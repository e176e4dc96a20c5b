#include "reid/signature_matching.hpp"

#include <algorithm>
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
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (options.strategy == MatchingStrategy::Spm) {
    double sum = 0, weight = 0;
    for (int j = 0; j < kJointCount; ++j) {
      const double theta = options.theta[static_cast<std::size_t>(j)];
      const auto& q = query.joints[static_cast<std::size_t>(j)];
      const auto& m = model.joints[static_cast<std::size_t>(j)];
      if (theta <= 0 || q.empty() || m.empty()) continue;
      double best = inf;
      for (const auto& a : q)
        for (const auto& b : m) best = std::min(best, descriptorDistance(a.values, b.values, options.distance));
      sum += theta * best;
      weight += theta;
    }
    return weight > 0 ? sum / weight : inf;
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
  double best = inf;
  for (const auto& [key, acc] : pairs)
    if (acc.second > 0) best = std::min(best, acc.first / acc.second);
  return best;
}

}  // namespace mvreid
