#include "fusion/fusion_evaluation.hpp"

#include <algorithm>
#include <limits>
#include <set>

namespace mvreid {
namespace {

struct Match {
  const FusedPersonRecord* fused;
  std::string person;
};

// Mean joint distance between a fused person's reprojections and an annotated person.
double matchCost(const FusionResults& results, const FusedPersonRecord& p, const Annotations& truth, int frameset,
                 const std::string& person) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t v = 0; v < results.cameras.size(); ++v) {
    const PersonAnnotation* a = findAnnotation(truth, frameset, results.cameras[v], person);
    if (!a) continue;
    const PoseError e = poseError(p.pose.reprojected[v], a->skeleton());
    sum += e.totalPx;
    count += e.joints;
  }
  return count ? sum / count : std::numeric_limits<double>::infinity();
}

std::vector<Match> matchPeople(const FusionResults& results, const FrameSetFusionRecord& f, const Annotations& truth,
                               const std::vector<std::string>& persons, double maxError) {
  struct Pair {
    double cost;
    std::size_t fused, person;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < f.people.size(); ++i)
    for (std::size_t q = 0; q < persons.size(); ++q) {
      const double c = matchCost(results, f.people[i], truth, f.frameset, persons[q]);
      if (c < maxError) pairs.push_back({c, i, q});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.cost < b.cost; });
  std::vector<bool> fusedUsed(f.people.size(), false), personUsed(persons.size(), false);
  std::vector<Match> out;
  for (const Pair& p : pairs) {
    if (fusedUsed[p.fused] || personUsed[p.person]) continue;
    fusedUsed[p.fused] = personUsed[p.person] = true;
    out.push_back({&f.people[p.fused], persons[p.person]});
  }
  return out;
}

}  // namespace

std::string fusionSeriesName(const FusionResults& results) {
  std::string name(fusionMethodName(results.options.method));
  if (results.options.flipAware && results.options.method != FusionMethod::ClusterCentroids) name += "+flip";
  if (results.options.robust) name += "+robust";
  // A floor-pass run is a different series from the same method without it.
  if (results.floorPass) name += "+floor";
  return name;
}

std::vector<std::string> fusionSeriesNames(const std::vector<FusionResults>& results) {
  std::vector<std::string> names;
  for (const auto& r : results) {
    const std::string base = fusionSeriesName(r);
    std::string name = base;
    for (int n = 2; std::find(names.begin(), names.end(), name) != names.end(); ++n)
      name = base + " (" + std::to_string(n) + ")";
    names.push_back(name);
  }
  return names;
}

FusionEvaluation evaluateFusionResults(const Annotations& truth, const std::vector<FusionResults>& results,
                                       const FusionEvaluationOptions& options) {
  FusionEvaluation out;
  const FusionResults* mre = nullptr;
  for (const auto& r : results)
    if (!mre && r.options.method == FusionMethod::MinimumReprojectionError) mre = &r;
  const std::vector<std::string> names = fusionSeriesNames(results);
  for (std::size_t ri = 0; ri < results.size(); ++ri) {
    const FusionResults& res = results[ri];
    const std::string& series = names[ri];
    for (const auto& f : res.framesets) {
      std::set<std::string> personSet;
      for (const auto& a : truth.items)
        if (a.frameset == f.frameset && !a.person.empty()) personSet.insert(a.person);
      const std::vector<std::string> persons(personSet.begin(), personSet.end());
      const auto matches = matchPeople(res, f, truth, persons, options.maxMatchErrorPx);
      if (ri == 0) {
        out.annotatedPeople += static_cast<int>(persons.size());
        out.matchedPeople += static_cast<int>(matches.size());
      }
      for (const Match& m : matches)
        for (std::size_t v = 0; v < res.cameras.size(); ++v) {
          const PersonAnnotation* a = findAnnotation(truth, f.frameset, res.cameras[v], m.person);
          if (!a) continue;
          const Skeleton2D gt = a->skeleton();
          const PictureKey key{f.frameset, res.cameras[v], m.person};
          out.evaluation.add(series, key, m.fused->pose.reprojected[v], gt);
          if (ri == 0 && v < m.fused->bestDetection.size() && m.fused->bestDetection[v])
            out.evaluation.add(kSingleCameraSeries, key, *m.fused->bestDetection[v], gt);
          if (&res == mre && m.fused->pose.viewUsed[v])
            out.evaluation.addReprojectionError(key, m.fused->pose.viewErrorPx[v]);
        }
    }
  }
  return out;
}

}  // namespace mvreid
