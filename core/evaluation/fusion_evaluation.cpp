#include "evaluation/fusion_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "reid/identity_labels.hpp"
#include "skeleton/skeleton_distance.hpp"

namespace mvreid {
namespace {

// The fused people of one frame-set that are annotated persons of it (fused_person_identity.hpp's
// rule, which does not depend on left and right), in person order, each with its distances as
// fused and mirrored over the annotated views.
std::vector<MatchedPersonEvaluation> matchPeople(const FusionResults& results, const FrameSetFusionRecord& f,
                                                 const Annotations& truth, const FusedIdentityOptions& options) {
  std::vector<MatchedPersonEvaluation> out;
  for (const IdentifiedPerson& p : identifyFusedPeople(f, results.cameras, &truth, options)) {
    if (!std::isfinite(p.distancePx)) continue;  // known by its detections only
    const FusedPersonRecord& fused = f.people[p.fused];
    SkeletonDistance d;
    int views = 0;
    for (std::size_t v = 0; v < results.cameras.size() && v < fused.pose.reprojected.size(); ++v) {
      const PersonAnnotation* a = findAnnotation(truth, f.frameset, results.cameras[v], p.person);
      if (!a) continue;
      const SkeletonDistance view = compareSkeletons(fused.pose.reprojected[v], a->skeleton());
      if (view.asIsJoints == 0) continue;
      ++views;
      d.add(view);
    }
    MatchedPersonEvaluation e;
    e.frameset = f.frameset;
    e.person = p.person;
    e.fused = static_cast<int>(p.fused);
    e.distancePx = d.sideFree();
    e.asFusedPx = d.asIs();
    e.mirroredPx = d.mirrored();
    e.mirrored = d.mirroredIsCloser();
    e.views = views;
    out.push_back(std::move(e));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.person < b.person; });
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
                                       const FusionEvaluationOptions& options, const Rig* rig) {
  FusionEvaluation out;
  // The annotated people triangulated, by (frame-set, person).
  std::map<std::pair<int, std::string>, PerJoint<std::optional<Eigen::Vector3d>>> located;
  if (rig)
    for (LocatedPerson& p : locateAnnotatedPeople(truth, *rig)) located[{p.frameset, p.person}] = p.joints;
  const FusionResults* mre = nullptr;
  for (const auto& r : results)
    if (!mre && r.options.method == FusionMethod::MinimumReprojectionError) mre = &r;
  const std::vector<std::string> names = fusionSeriesNames(results);
  for (std::size_t ri = 0; ri < results.size(); ++ri) {
    const FusionResults& res = results[ri];
    const std::string& series = names[ri];
    PeopleEvaluation people;
    people.series = series;
    double mirroredSum = 0.0, unmirroredSum = 0.0;
    int mirroredPictures = 0;
    SkeletonDistance joints3d;
    for (const auto& f : res.framesets) {
      std::set<std::string> personSet;
      for (const auto& a : truth.items)
        if (a.frameset == f.frameset && !a.person.empty()) personSet.insert(a.person);
      const std::vector<std::string> persons(personSet.begin(), personSet.end());
      const auto matches = matchPeople(res, f, truth, options.identity);
      people.annotated += static_cast<int>(persons.size());
      people.matched += static_cast<int>(matches.size());
      for (MatchedPersonEvaluation m : matches) {
        const FusedPersonRecord& fused = f.people[static_cast<std::size_t>(m.fused)];
        people.mirrored += m.mirrored;
        if (const auto l = located.find({f.frameset, m.person}); l != located.end()) {
          const SkeletonDistance d = compareSkeletons(fused.pose.skeleton, l->second);
          m.joints3d = d.asIsJoints;
          if (d.asIsJoints > 0) {
            m.jointErrorM = d.asIs();
            m.sideFreeJointErrorM = d.sideFree();
          }
          joints3d.add(d);
        }
        for (std::size_t v = 0; v < res.cameras.size(); ++v) {
          const PersonAnnotation* a = findAnnotation(truth, f.frameset, res.cameras[v], m.person);
          if (!a || v >= fused.pose.reprojected.size()) continue;
          const Skeleton2D gt = a->skeleton();
          const PictureKey key{f.frameset, res.cameras[v], m.person};
          out.evaluation.add(series, key, fused.pose.reprojected[v], gt);
          if (m.mirrored) {
            mirroredSum += poseError(fused.pose.reprojected[v], gt).totalPx;
            unmirroredSum += poseError(fused.pose.reprojected[v].mirrored(), gt).totalPx;
            ++mirroredPictures;
          }
          if (ri == 0 && v < fused.bestDetection.size() && fused.bestDetection[v])
            out.evaluation.add(kSingleCameraSeries, key, *fused.bestDetection[v], gt);
          if (&res == mre && fused.pose.viewUsed[v]) out.evaluation.addReprojectionError(key, fused.pose.viewErrorPx[v]);
        }
        people.people.push_back(m);
      }
    }
    if (mirroredPictures > 0) {
      people.mirroredErrorPx = mirroredSum / mirroredPictures;
      people.unmirroredErrorPx = unmirroredSum / mirroredPictures;
    }
    if (joints3d.asIsJoints > 0) {
      people.jointErrorM = joints3d.asIs();
      people.sideFreeJointErrorM = joints3d.sideFree();
    }
    if (ri == 0) {
      out.annotatedPeople = people.annotated;
      out.matchedPeople = people.matched;
    }
    out.people.push_back(std::move(people));
  }
  return out;
}

namespace {

Json numberOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace

Json peopleEvaluationToJson(const std::vector<PeopleEvaluation>& people) {
  Json out = Json::array();
  for (const PeopleEvaluation& p : people) {
    Json persons = Json::array();
    for (const MatchedPersonEvaluation& m : p.people)
      persons.push_back({{"frameset", m.frameset},
                         {"person", m.person},
                         {"fused", m.fused},
                         {"mirrored", m.mirrored},
                         {"views", m.views},
                         {"distance_px", numberOrNull(m.distancePx)},
                         {"as_fused_px", numberOrNull(m.asFusedPx)},
                         {"mirrored_px", numberOrNull(m.mirroredPx)},
                         {"joints_3d", m.joints3d},
                         {"joint_error_m", {{"as_fused", numberOrNull(m.jointErrorM)},
                                            {"side_free", numberOrNull(m.sideFreeJointErrorM)}}}});
    out.push_back({{"series", p.series},
                   {"annotated", p.annotated},
                   {"matched", p.matched},
                   {"mirrored", p.mirrored},
                   {"mirrored_error_px", {{"as_fused", numberOrNull(p.mirroredErrorPx)},
                                          {"unmirrored", numberOrNull(p.unmirroredErrorPx)}}},
                   {"joint_error_m", {{"as_fused", numberOrNull(p.jointErrorM)},
                                      {"side_free", numberOrNull(p.sideFreeJointErrorM)}}},
                   {"persons", persons}});
  }
  return out;
}

std::string peopleEvaluationTable(const std::vector<PeopleEvaluation>& people) {
  std::string out = "People (matched however they face)";
  char buf[64];
  const auto row = [&](const char* label, const auto& value) {
    std::snprintf(buf, sizeof buf, "  %-23s", label);
    out += buf;
    for (const PeopleEvaluation& p : people) out += value(p);
    out += "\n";
  };
  for (const PeopleEvaluation& p : people) {
    std::snprintf(buf, sizeof buf, " %20s", p.series.c_str());
    out += buf;
  }
  out += "\n";
  const auto count = [&](int PeopleEvaluation::*field) {
    return [&buf, field](const PeopleEvaluation& p) {
      std::snprintf(buf, sizeof buf, " %20d", p.*field);
      return std::string(buf);
    };
  };
  const auto px = [&](double PeopleEvaluation::*field) {
    return [&buf, field](const PeopleEvaluation& p) {
      if (!std::isfinite(p.*field)) return std::string("                    -");
      std::snprintf(buf, sizeof buf, " %20.1f", p.*field);
      return std::string(buf);
    };
  };
  row("annotated", count(&PeopleEvaluation::annotated));
  row("matched", count(&PeopleEvaluation::matched));
  row("mirrored", count(&PeopleEvaluation::mirrored));
  row("mirrored eq. 4.1 [px]", px(&PeopleEvaluation::mirroredErrorPx));
  row("  as if unmirrored", px(&PeopleEvaluation::unmirroredErrorPx));
  const auto cm = [&](double PeopleEvaluation::*field) {
    return [&buf, field](const PeopleEvaluation& p) {
      if (!std::isfinite(p.*field)) return std::string("                    -");
      std::snprintf(buf, sizeof buf, " %20.1f", 100.0 * (p.*field));
      return std::string(buf);
    };
  };
  row("3D joint error [cm]", cm(&PeopleEvaluation::jointErrorM));
  row("  left/right free", cm(&PeopleEvaluation::sideFreeJointErrorM));
  return out;
}

}  // namespace mvreid
