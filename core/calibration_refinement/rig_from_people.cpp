#include "calibration_refinement/rig_from_people.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <Eigen/Geometry>

#include "geometry/projection.hpp"
#include "skeleton/skeleton.hpp"
#include "util/error.hpp"
#include "util/median.hpp"

namespace mvreid {
namespace {

std::string quoted(const std::string& id) { return "camera \"" + id + "\""; }

struct PairData {
  std::vector<Eigen::Vector2d> a, b;  // normalised coordinates
  std::vector<std::size_t> track;
  std::optional<RelativePose> pose;
};

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

std::string format(const char* f, double a) {
  char s[64];
  std::snprintf(s, sizeof s, f, a);
  return s;
}

}  // namespace

void checkRigFromPeopleOptions(const RigFromPeopleOptions& o) {
  if (!(o.ransacThresholdPx > 0)) throw Error("", "", "ransac-threshold", "must be a positive number of pixels");
  if (!(o.confidence > 0 && o.confidence < 1)) throw Error("", "", "confidence", "must be between 0 and 1");
  if (o.minPairInliers < 5) throw Error("", "", "min-pair-inliers", "must be at least 5 (the five-point solver's)");
  if (!o.scale.personHeight && !o.scale.bone)
    throw Error("", "", "person-height",
                "a rig found from people has no scale of its own: give a person's height (--person-height) or a bone's length (--bone-length)");
  if (o.scale.personHeight && !(*o.scale.personHeight > 0.3 && *o.scale.personHeight < 3.0))
    throw Error("", "", "person-height", "expected metres between 0.3 and 3, got " + format("%g", *o.scale.personHeight));
  if (o.scale.bone && (*o.scale.bone < 0 || *o.scale.bone >= static_cast<int>(skeletonBones().size())))
    throw Error("", "", "bone-length", "no such bone");
  if (o.scale.bone && !(o.scale.boneLength > 0.01 && o.scale.boneLength < 2.0))
    throw Error("", "", "bone-length", "expected metres between 0.01 and 2, got " + format("%g", o.scale.boneLength));
  checkRigRefinementOptions(o.refinement);
}

RigFromPeople rigFromPeople(const Rig& intrinsics, const std::vector<JointTrack>& tracks, const RigFromPeopleOptions& o) {
  checkRigFromPeopleOptions(o);
  const std::size_t n = intrinsics.cameras.size();
  if (n < 2) throw Error("", "", "", "finding a rig needs two cameras or more, the calibration has " + std::to_string(n));
  const Progress& progress = o.refinement.progress;
  RigFromPeople r;

  // Every pair's correspondences, in normalised undistorted coordinates.
  std::vector<std::vector<PairData>> pairs(n, std::vector<PairData>(n));
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const auto& views = tracks[i].views;
    for (std::size_t p = 0; p < views.size(); ++p)
      for (std::size_t q = 0; q < views.size(); ++q) {
        const std::size_t a = views[p].camera, b = views[q].camera;
        if (a >= n || b >= n || a >= b) continue;
        PairData& d = pairs[a][b];
        d.a.push_back(pixelToNormalized(intrinsics.cameras[a], views[p].pixel));
        d.b.push_back(pixelToNormalized(intrinsics.cameras[b], views[q].pixel));
        d.track.push_back(i);
      }
  }
  auto focal = [&](std::size_t c) { return 0.5 * (intrinsics.cameras[c].K(0, 0) + intrinsics.cameras[c].K(1, 1)); };
  std::size_t done = 0;
  const std::size_t total = n * (n - 1) / 2;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      progress(done++, total + 1, "relative pose " + intrinsics.cameras[a].id + "-" + intrinsics.cameras[b].id);
      progress.throwIfCancelled();
      PairData& d = pairs[a][b];
      CameraPairReport pr{a, b, static_cast<int>(d.a.size()), 0, false, {}};
      if (d.a.size() < static_cast<std::size_t>(o.minPairInliers)) {
        pr.problem = "too few shared joints";
      } else {
        try {
          d.pose = relativePoseFivePoint(d.a, d.b, o.ransacThresholdPx / (0.5 * (focal(a) + focal(b))), o.confidence);
          pr.inliers = d.pose->inlierCount;
          if (pr.inliers < o.minPairInliers) pr.problem = "too few inliers";
        } catch (const Error& e) {
          pr.problem = e.reason();
        }
      }
      r.pairs.push_back(pr);
    }
  auto report = [&](std::size_t a, std::size_t b) -> CameraPairReport& {
    if (a > b) std::swap(a, b);
    for (auto& p : r.pairs)
      if (p.first == a && p.second == b) return p;
    throw Error("no such camera pair");
  };

  // Prim's maximum spanning tree by inliers, from the first camera.
  std::vector<bool> placed(n, false);
  std::vector<Eigen::Matrix3d> R(n, Eigen::Matrix3d::Identity());
  std::vector<Eigen::Vector3d> t(n, Eigen::Vector3d::Zero());
  placed[0] = true;
  r.order.push_back(0);
  TriangulationOptions to;
  to.weighted = true;
  Rig current = intrinsics;
  current.world = WorldFrame::FirstCamera;
  // The pair's pose as x_b = Rab x_a + tab.
  auto edge = [&](std::size_t a, std::size_t b) {
    const RelativePose& rel = *pairs[std::min(a, b)][std::max(a, b)].pose;
    return a < b ? std::pair{rel.R, rel.t} : std::pair{Eigen::Matrix3d(rel.R.transpose()), Eigen::Vector3d(-rel.R.transpose() * rel.t)};
  };
  // For camera b reached from a: per joint already triangulated by the placed cameras and seen by
  // b, the distance along tab that puts it on b's ray u: u x (Rb X + Rab t_a + s tab) = 0.
  auto scalesOf = [&](std::size_t a, std::size_t b) {
    const auto [Rab, tab] = edge(a, b);
    const Eigen::Matrix3d Rb = Rab * R[a];
    std::vector<double> scales;
    for (const JointTrack& tr : tracks) {
      std::vector<Observation> known;
      const Observation* mine = nullptr;
      for (const Observation& v : tr.views) {
        if (v.camera >= n) continue;
        if (placed[v.camera]) known.push_back(v);
        if (v.camera == b) mine = &v;
      }
      if (!mine || known.size() < 2) continue;
      const TriangulatedPoint X = triangulate(current, known, to);
      if (!X) continue;
      const Eigen::Vector2d xn = pixelToNormalized(intrinsics.cameras[b], mine->pixel);
      const Eigen::Vector3d u(xn.x(), xn.y(), 1.0);
      const Eigen::Vector3d c = u.cross(tab), d = u.cross(Rb * *X.point + Rab * t[a]);
      if (c.norm() < 1e-6 * u.norm()) continue;
      const double si = -c.dot(d) / c.squaredNorm();
      if (si > 0 && std::isfinite(si)) scales.push_back(si);
    }
    return scales;
  };
  constexpr std::size_t kMinScaleJoints = 5;
  for (std::size_t step = 1; step < n; ++step) {
    // The pair with the most inliers from a camera placed to one that is not, among those whose
    // new camera shares enough triangulated joints with the placed ones to set its distance (the
    // first pair sets the unit).
    int best = -1;
    std::size_t from = 0, to_ = 0;
    std::vector<double> scales;
    std::string scaleProblem;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = 0; b < n; ++b) {
        if (!placed[a] || placed[b]) continue;
        const CameraPairReport& p = report(a, b);
        if (!p.problem.empty() || p.inliers <= best) continue;
        std::vector<double> sc;
        if (step > 1) {
          sc = scalesOf(a, b);
          if (sc.size() < kMinScaleJoints) {
            scaleProblem = quoted(intrinsics.cameras[b].id) + ": a scale that cannot be fixed: it shares " +
                           std::to_string(sc.size()) + " joints with two or more cameras placed before it (at least " +
                           std::to_string(kMinScaleJoints) + " are needed to set its distance)";
            continue;
          }
        }
        best = p.inliers;
        from = a;
        to_ = b;
        scales = std::move(sc);
      }
    if (best < 0) {
      if (!scaleProblem.empty()) throw Error(scaleProblem);
      // Name the first camera that cannot be placed and its best pair with the cameras placed.
      for (std::size_t b = 0; b < n; ++b) {
        if (placed[b]) continue;
        int most = 0;
        std::string with;
        for (std::size_t a = 0; a < n; ++a)
          if (placed[a] && report(a, b).correspondences >= most) {
            most = report(a, b).correspondences;
            with = intrinsics.cameras[a].id;
          }
        throw Error("", quoted(intrinsics.cameras[b].id), "",
                    "cannot be placed: too few shared observations with the cameras placed (at most " + std::to_string(most) +
                        " joints shared, with camera \"" + with + "\"; a pair needs " + std::to_string(o.minPairInliers) +
                        " inliers of the five-point solver)");
      }
    }
    report(from, to_).tree = true;
    const auto [Rab, tab] = edge(from, to_);
    R[to_] = Rab * R[from];
    const double s = step > 1 ? median(scales) : 1.0;
    t[to_] = Rab * t[from] + s * tab;
    placed[to_] = true;
    r.order.push_back(to_);
    current.cameras[to_].R = R[to_];
    current.cameras[to_].t = t[to_];
  }
  for (std::size_t c = 0; c < n; ++c) {
    current.cameras[c].R = R[c];
    current.cameras[c].t = t[c];
  }
  progress(total, total + 1, "bundle adjustment");

  // The scale, once from the chained rig (so that the bundle adjustment and its report work in
  // metres) and again from its result.
  auto measure = [&](const Rig& rig) {
    std::vector<double> m = o.scale.personHeight ? peopleHeights(rig, tracks) : boneLengths(rig, tracks, *o.scale.bone);
    if (m.empty())
      throw Error("", "", o.scale.personHeight ? "person-height" : "bone-length",
                  "a scale that cannot be fixed: no person of the frame-sets has " +
                      (o.scale.personHeight ? std::string("a head, neck, both hips, a knee and an ankle triangulated")
                                            : "the bone " + boneName(*o.scale.bone) + " triangulated"));
    const double med = median(m);
    if (!(med > 0)) throw Error("", "", "", "a scale that cannot be fixed: the people measure 0");
    return std::pair{m, (o.scale.personHeight ? *o.scale.personHeight : o.scale.boneLength) / med};
  };
  const double first = measure(current).second;
  for (Camera& c : current.cameras) c.t *= first;
  r.chained = current;

  RigRefinementOptions ro = o.refinement;
  ro.world = RefinementWorld::FirstCamera;
  r.refinement = refineRig(current, tracks, ro);
  const auto [measures, again] = measure(r.refinement.rig);
  r.metresPerUnit = first * again;
  r.rig = r.refinement.rig;
  for (Camera& c : r.rig.cameras) c.t *= again;
  r.measured.people = static_cast<int>(measures.size());
  r.measured.median = median(measures) * again;
  r.measured.p10 = quantile(measures, 0.1) * again;
  r.measured.p90 = quantile(measures, 0.9) * again;
  r.rig.world = r.chained.world = WorldFrame::FirstCamera;
  r.rig.source.format = "from-people";
  r.rig.source.convention = "world-to-camera R,t (first camera as world)";
  r.rig.source.units = "metres";
  progress(total + 1, total + 1, "done");
  return r;
}

Json rigFromPeopleToJson(const RigFromPeople& r) {
  Json pairs = Json::array();
  for (const CameraPairReport& p : r.pairs) {
    Json j = {{"cameras", {r.rig.cameras[p.first].id, r.rig.cameras[p.second].id}},
              {"correspondences", p.correspondences},
              {"inliers", p.inliers},
              {"spanning_tree", p.tree}};
    if (!p.problem.empty()) j["problem"] = p.problem;
    pairs.push_back(std::move(j));
  }
  Json order = Json::array();
  for (std::size_t c : r.order) order.push_back(r.rig.cameras[c].id);
  return {{"schema", "mvreid.calibration_from_people"},
          {"version", 1},
          {"pairs", pairs},
          {"order", order},
          {"scale", {{"metres_per_unit", r.metresPerUnit},
                     {"people", r.measured.people},
                     {"median", r.measured.median},
                     {"p10", r.measured.p10},
                     {"p90", r.measured.p90}}},
          {"bundle_adjustment", rigRefinementToJson(r.refinement)}};
}

std::string rigFromPeopleText(const RigFromPeople& r) {
  std::string s = "Camera pairs (five-point RANSAC):\n";
  char line[256];
  for (const CameraPairReport& p : r.pairs) {
    std::snprintf(line, sizeof line, "  %-10s %-10s %6d joints %6d inliers%s%s\n", r.rig.cameras[p.first].id.c_str(),
                  r.rig.cameras[p.second].id.c_str(), p.correspondences, p.inliers, p.tree ? "  (spanning tree)" : "",
                  p.problem.empty() ? "" : ("  " + p.problem).c_str());
    s += line;
  }
  s += "Placed in the order:";
  for (std::size_t c : r.order) s += " " + r.rig.cameras[c].id;
  std::snprintf(line, sizeof line,
                "\nScale: %d people measured, median %.3f m (p10 %.3f, p90 %.3f) after scaling by %.4f m per unit\n\n",
                r.measured.people, r.measured.median, r.measured.p10, r.measured.p90, r.metresPerUnit);
  s += line;
  return s + rigRefinementText(r.refinement);
}

}  // namespace mvreid
