#include "evaluation/fusion_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "util/median.hpp"

namespace mvreid {
namespace {

std::string csvNumber(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", *v);
  return text;
}

std::string csvName(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

struct Pairing {
  int paired = 0;
  std::optional<double> meanDistance;
};

// Greedy pairing by ascending distance (`distance` of two skeletons), as eval-pose pairs fused
// and annotated people; pairs farther than maxDistance (or at it, unless `inclusive`) are not made.
Pairing pairPeople(const FrameSetFusionRecord& a, const FrameSetFusionRecord& b, double maxDistance,
                   std::optional<double> (*distance)(const Skeleton3D&, const Skeleton3D&), bool inclusive) {
  struct Pair {
    double distance;
    std::size_t i, j;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < a.people.size(); ++i)
    for (std::size_t j = 0; j < b.people.size(); ++j)
      if (const auto d = distance(a.people[i].pose.skeleton, b.people[j].pose.skeleton);
          d && (*d < maxDistance || (inclusive && *d == maxDistance)))
        pairs.push_back({*d, i, j});
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.distance < y.distance; });
  std::vector<bool> usedA(a.people.size(), false), usedB(b.people.size(), false);
  Pairing out;
  double sum = 0.0;
  for (const Pair& p : pairs) {
    if (usedA[p.i] || usedB[p.j]) continue;
    usedA[p.i] = usedB[p.j] = true;
    ++out.paired;
    sum += p.distance;
  }
  if (out.paired) out.meanDistance = sum / out.paired;
  return out;
}

std::optional<double> lookup(const std::map<int, double>& means, int frameset) {
  const auto it = means.find(frameset);
  return it == means.end() ? std::nullopt : std::optional<double>(it->second);
}

}  // namespace

std::optional<double> FrameSetComparison::poseErrorChangePx() const {
  if (!poseErrorPx[0] || !poseErrorPx[1]) return std::nullopt;
  return *poseErrorPx[1] - *poseErrorPx[0];
}

const FrameSetComparison* FusionComparison::find(int frameset) const {
  for (const auto& f : framesets)
    if (f.frameset == frameset) return &f;
  return nullptr;
}

std::optional<double> meanJointDistance(const Skeleton3D& a, const Skeleton3D& b) {
  double sum = 0.0;
  int n = 0;
  for (int j = 0; j < kJointCount; ++j) {
    if (!a.valid[j] || !b.valid[j]) continue;
    sum += (a.joints[j] - b.joints[j]).norm();
    ++n;
  }
  return n ? std::optional<double>(sum / n) : std::nullopt;
}

std::optional<double> medianJointDistance(const Skeleton3D& a, const Skeleton3D& b) {
  std::vector<double> d;
  for (int j = 0; j < kJointCount; ++j)
    if (a.valid[j] && b.valid[j]) d.push_back((a.joints[j] - b.joints[j]).norm());
  if (d.empty()) return std::nullopt;
  return median(std::move(d));
}

int ReferenceComparison::right() const {
  return static_cast<int>(std::count_if(framesets.begin(), framesets.end(), [](const auto& f) { return f.right(); }));
}

const FrameSetReferenceComparison* ReferenceComparison::find(int frameset) const {
  for (const auto& f : framesets)
    if (f.frameset == frameset) return &f;
  return nullptr;
}

ReferenceComparison compareWithReference(const FusionResults& run, const FusionResults& reference,
                                         const ReferenceComparisonOptions& options) {
  ReferenceComparison out;
  std::vector<const FrameSetFusionRecord*> order;
  for (const auto& f : reference.framesets) order.push_back(&f);
  std::stable_sort(order.begin(), order.end(), [](const auto* x, const auto* y) { return x->frameset < y->frameset; });
  for (const FrameSetFusionRecord* ref : order) {
    FrameSetReferenceComparison c;
    c.frameset = ref->frameset;
    c.referencePeople = static_cast<int>(ref->people.size());
    const FrameSetFusionRecord* mine = run.find(ref->frameset);
    const FrameSetFusionRecord none{ref->frameset, std::nullopt, {}};
    if (!mine) mine = &none;
    c.people = static_cast<int>(mine->people.size());
    for (const auto& r : ref->people) {
      std::optional<double> nearest;
      for (const auto& p : mine->people)
        if (const auto d = medianJointDistance(p.pose.skeleton, r.pose.skeleton); d && (!nearest || *d < *nearest)) nearest = d;
      c.nearestMetres.push_back(nearest);
    }
    c.matched = pairPeople(*mine, *ref, options.maxDistanceMetres, medianJointDistance, true).paired;
    out.framesets.push_back(std::move(c));
  }
  return out;
}

std::string referenceComparisonCsv(const ReferenceComparison& comparison) {
  std::string csv = "frameset,people,reference_people,matched,others,right,nearest_m\n";
  for (const auto& f : comparison.framesets) {
    csv += std::to_string(f.frameset) + "," + std::to_string(f.people) + "," + std::to_string(f.referencePeople) + "," +
           std::to_string(f.matched) + "," + std::to_string(f.others()) + "," + (f.right() ? "1" : "0") + ",";
    for (std::size_t i = 0; i < f.nearestMetres.size(); ++i) csv += (i ? ";" : "") + csvNumber(f.nearestMetres[i]);
    csv += "\n";
  }
  return csv;
}

const std::vector<double>* perPictureSeries(const PoseEvaluationReport& report, const std::string& name) {
  const auto it = report.perPictureErrorPx.find(name);
  return it == report.perPictureErrorPx.end() ? nullptr : &it->second;
}

std::map<int, double> frameSetMeans(const PoseEvaluationReport& report, const std::vector<double>& series) {
  std::map<int, std::pair<double, int>> sums;
  for (std::size_t i = 0; i < report.pictures.size() && i < series.size(); ++i) {
    if (!std::isfinite(series[i])) continue;
    auto& [sum, n] = sums[report.pictures[i].frameset];
    sum += series[i];
    ++n;
  }
  std::map<int, double> out;
  for (const auto& [fs, s] : sums) out[fs] = s.first / s.second;
  return out;
}

FusionComparison compareFusionResults(const FusionResults& first, const FusionResults& second, const Annotations* truth,
                                      const FusionComparisonOptions& options) {
  FusionComparison out;
  const std::array<const FusionResults*, 2> runs{&first, &second};
  const std::vector<std::string> names = fusionSeriesNames({first, second});
  out.names = {names[0], names[1]};
  for (std::size_t r = 0; r < 2; ++r) out.summaries[r] = summarizeFusionResults(*runs[r]);

  std::array<std::map<int, double>, 2> poseMeans;
  std::map<int, double> singleMeans;
  if (truth) {
    const FusionEvaluation ev = evaluateFusionResults(*truth, {first, second}, options.evaluation);
    if (!ev.evaluation.empty()) {
      out.report = ev.evaluation.report();
      for (std::size_t r = 0; r < 2; ++r)
        if (const auto* s = perPictureSeries(*out.report, out.names[r])) poseMeans[r] = frameSetMeans(*out.report, *s);
      if (const auto* s = perPictureSeries(*out.report, kSingleCameraSeries)) singleMeans = frameSetMeans(*out.report, *s);
    }
  }

  std::set<int> indices;
  for (const FusionResults* r : runs)
    for (const auto& f : r->framesets) indices.insert(f.frameset);
  for (int index : indices) {
    FrameSetComparison c;
    c.frameset = index;
    for (std::size_t r = 0; r < 2; ++r) {
      if (const FrameSetFusionSummary* s = out.summaries[r].find(index)) c.run[r] = *s;
      c.poseErrorPx[r] = lookup(poseMeans[r], index);
    }
    c.singleCameraPx = lookup(singleMeans, index);
    const FrameSetFusionRecord* a = first.find(index);
    const FrameSetFusionRecord* b = second.find(index);
    if (a && b) {
      const Pairing p = pairPeople(*a, *b, options.maxPairDistanceMetres, meanJointDistance, false);
      c.paired = p.paired;
      c.pairDistanceMetres = p.meanDistance;
    }
    out.framesets.push_back(c);
  }
  return out;
}

std::string fusionComparisonCsv(const FusionComparison& comparison) {
  const auto& [a, b] = comparison.names;
  std::string csv = "frameset";
  for (const std::string& n : {a, b})
    for (const char* column : {"people", "reprojection_px", "implausible"}) csv += "," + csvName(n + " " + column);
  csv += ",paired_people,pair_distance_m";
  if (comparison.report) csv += ",single_camera_best_px," + csvName(a + " pose_error_px") + "," + csvName(b + " pose_error_px") + ",change_px";
  csv += "\n";
  for (const auto& f : comparison.framesets) {
    csv += std::to_string(f.frameset);
    for (const auto& run : f.run) {
      if (!run) {
        csv += ",,,";
        continue;
      }
      csv += "," + std::to_string(run->people) + "," + csvNumber(run->people ? std::optional<double>(run->reprojectionErrorPx) : std::nullopt) +
             "," + std::to_string(run->implausible);
    }
    csv += "," + std::to_string(f.paired) + "," + csvNumber(f.pairDistanceMetres);
    if (comparison.report)
      csv += "," + csvNumber(f.singleCameraPx) + "," + csvNumber(f.poseErrorPx[0]) + "," + csvNumber(f.poseErrorPx[1]) + "," +
             csvNumber(f.poseErrorChangePx());
    csv += "\n";
  }
  return csv;
}

}  // namespace mvreid
