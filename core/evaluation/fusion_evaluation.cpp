#include "evaluation/fusion_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "fusion/fused_person_identity.hpp"

namespace mvreid {
namespace {

struct Match {
  const FusedPersonRecord* fused;
  std::string person;
};

// The fused people of one frame-set that are annotated persons of it (fused_person_identity.hpp),
// nearest first.
std::vector<Match> matchPeople(const FusionResults& results, const FrameSetFusionRecord& f, const Annotations& truth,
                               const FusedIdentityOptions& options) {
  std::vector<Match> out;
  for (const IdentifiedPerson& p : identifyFusedPeople(f, results.cameras, &truth, options))
    if (std::isfinite(p.distancePx)) out.push_back({&f.people[p.fused], p.person});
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
      const auto matches = matchPeople(res, f, truth, options.identity);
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
