#include "calibration_refinement/rig_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "geometry/projection.hpp"
#include "skeleton/skeleton.hpp"
#include "util/error.hpp"
#include "util/median.hpp"

namespace mvreid {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegrees = 180.0 / std::numbers::pi;

std::string quoted(const std::string& id) { return "camera \"" + id + "\""; }

// Standard deviations of a point cloud along its principal axes, largest first.
Eigen::Vector3d principalSpread(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 2) return Eigen::Vector3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : points) C += (p - mean) * (p - mean).transpose();
  C /= static_cast<double>(points.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
  const Eigen::Vector3d v = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();  // ascending
  return {v[2], v[1], v[0]};
}

// Lines (2nd spread below 1 % of the first) leave a rotation about them free.
bool collinear(const Eigen::Vector3d& spread) { return !(spread[1] > 0.01 * spread[0]); }

double coverageOf(const Camera& c, const std::vector<Eigen::Vector2d>& pixels) {
  if (pixels.empty() || c.width <= 0 || c.height <= 0) return 0.0;
  Eigen::Vector2d lo = pixels[0], hi = pixels[0];
  for (const auto& p : pixels) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector2d size(c.width, c.height);
  const Eigen::Vector2d a = lo.cwiseMax(Eigen::Vector2d::Zero()), b = hi.cwiseMin(size);
  if (b.x() <= a.x() || b.y() <= a.y()) return 0.0;
  return (b.x() - a.x()) * (b.y() - a.y()) / (size.x() * size.y());
}

std::string format(const char* f, double a) {
  char s[64];
  std::snprintf(s, sizeof s, f, a);
  return s;
}

Json statsJson(const ReprojectionStats& s) {
  Json j = {{"observations", s.count}};
  j["median_px"] = std::isfinite(s.medianPx) ? Json(s.medianPx) : Json(nullptr);
  j["p90_px"] = std::isfinite(s.p90Px) ? Json(s.p90Px) : Json(nullptr);
  return j;
}

std::string statsText(const ReprojectionStats& s) {
  if (s.count == 0 || !std::isfinite(s.medianPx)) return "     -/-     ";
  char b[32];
  std::snprintf(b, sizeof b, "%6.2f/%-6.2f", s.medianPx, s.p90Px);
  return b;
}

}  // namespace

std::string refinedParametersName(RefinedParameters p) {
  switch (p) {
    case RefinedParameters::Extrinsics: return "extrinsics";
    case RefinedParameters::Focal: return "focal";
    case RefinedParameters::Intrinsics: return "intrinsics";
  }
  return "extrinsics";
}

RefinedParameters refinedParametersFromName(const std::string& name, const std::string& field) {
  if (name == "extrinsics") return RefinedParameters::Extrinsics;
  if (name == "focal") return RefinedParameters::Focal;
  if (name == "intrinsics") return RefinedParameters::Intrinsics;
  throw Error("", "", field, "expected extrinsics, focal or intrinsics, got \"" + name + "\"");
}

std::string robustLossName(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::Squared: return "squared";
    case RobustLoss::Huber: return "huber";
    case RobustLoss::Cauchy: return "cauchy";
  }
  return "huber";
}

RobustLoss robustLossFromName(const std::string& name, const std::string& field) {
  if (name == "squared" || name == "none") return RobustLoss::Squared;
  if (name == "huber") return RobustLoss::Huber;
  if (name == "cauchy") return RobustLoss::Cauchy;
  throw Error("", "", field, "expected squared, huber or cauchy, got \"" + name + "\"");
}

void checkRigRefinementOptions(const RigRefinementOptions& o) {
  if (!(o.lossScalePx > 0) || !std::isfinite(o.lossScalePx))
    throw Error("", "", "loss-scale", "must be a positive number of pixels");
  if (o.maxIterations < 1) throw Error("", "", "iterations", "must be at least 1");
  if (o.threads < 1) throw Error("", "", "threads", "must be at least 1");
  if (o.minObservations < 6) throw Error("", "", "min-observations", "must be at least 6 (a camera's pose has 6 degrees of freedom)");
  if (o.minTracks < 1) throw Error("", "", "min-tracks", "must be at least 1");
}

ReprojectionStats reprojectionStats(std::vector<double> e) {
  ReprojectionStats s;
  s.count = static_cast<int>(e.size());
  if (e.empty()) {
    s.medianPx = s.p90Px = kNaN;
    return s;
  }
  std::sort(e.begin(), e.end());
  auto quantile = [&e](double q) {
    const double pos = q * static_cast<double>(e.size() - 1);
    const std::size_t i = static_cast<std::size_t>(std::floor(pos));
    const double f = pos - static_cast<double>(i);
    return i + 1 < e.size() ? e[i] * (1 - f) + e[i + 1] * f : e[i];
  };
  s.medianPx = quantile(0.5);
  s.p90Px = quantile(0.9);
  return s;
}

TrackErrors measureTracks(const Rig& rig, const std::vector<JointTrack>& tracks) {
  TrackErrors out;
  out.perCamera.resize(rig.cameras.size());
  out.perJoint.resize(kJointCount);
  TriangulationOptions to;
  to.weighted = true;
  for (const JointTrack& t : tracks) {
    const TriangulatedPoint p = triangulate(rig, t.views, to);
    if (!p) continue;
    ++out.triangulated;
    for (std::size_t i = 0; i < t.views.size(); ++i) {
      const double e = p.reprojectionErrorPx[i];
      if (!std::isfinite(e)) continue;
      out.perCamera[t.views[i].camera].push_back(e);
      out.perJoint[static_cast<std::size_t>(t.joint)].push_back(e);
      out.all.push_back(e);
    }
  }
  return out;
}

RigRefinement refineRig(const Rig& input, const std::vector<JointTrack>& tracksIn, const RigRefinementOptions& o) {
  checkRigRefinementOptions(o);
  const std::size_t n = input.cameras.size();
  if (n < 2) throw Error("", "", "", "a refinement needs two cameras or more, the calibration has " + std::to_string(n));
  double spreadOfCentres = 0;
  for (const Camera& c : input.cameras) spreadOfCentres = std::max(spreadOfCentres, (c.centre() - input.cameras[0].centre()).norm());
  if (!(spreadOfCentres > 1e-6)) throw Error("", "", "", "the cameras' centres coincide: the calibration has no scale to keep");
  RigRefinement r;
  r.options = o;
  r.options.progress = {};
  o.progress(0, 3, "triangulating");

  // The joints as the original calibration triangulates them.
  TriangulationOptions to;
  to.weighted = true;
  std::vector<JointTrack> tracks;
  std::vector<Eigen::Vector3d> points;
  for (JointTrack t : tracksIn) {
    std::erase_if(t.views, [&](const Observation& v) { return v.camera >= n || !(v.weight > 0) || !v.pixel.allFinite(); });
    if (!o.confidenceWeights)
      for (Observation& v : t.views) v.weight = 1.0;
    if (t.views.size() < 2) continue;
    const TriangulatedPoint p = triangulate(input, t.views, to);
    if (!p) continue;
    tracks.push_back(std::move(t));
    points.push_back(*p.point);
  }
  if (static_cast<int>(tracks.size()) < o.minTracks)
    throw Error("", "", "", "too few shared observations: " + std::to_string(tracks.size()) +
                                " joints seen by two cameras or more could be triangulated, at least " +
                                std::to_string(o.minTracks) + " are needed");
  const Eigen::Vector3d spread = principalSpread(points);
  if (collinear(spread))
    throw Error("", "", "", "degenerate configuration: the people's joints lie on a line (" +
                                format("%.1f", 100 * spread[1]) + " cm across, " + format("%.2f", spread[0]) +
                                " m along): the cameras' rotations about it cannot be found");
  r.tracks = static_cast<int>(tracks.size());

  std::vector<int> counts(n, 0);
  std::vector<std::vector<Eigen::Vector3d>> seen(n);
  std::vector<std::vector<Eigen::Vector2d>> pixels(n);
  for (std::size_t i = 0; i < tracks.size(); ++i)
    for (const Observation& v : tracks[i].views) {
      ++counts[v.camera];
      seen[v.camera].push_back(points[i]);
      pixels[v.camera].push_back(v.pixel);
    }
  for (int c : counts) r.observations += c;

  std::size_t anchor = 0;
  if (o.world == RefinementWorld::Dataset)
    anchor = static_cast<std::size_t>(std::max_element(counts.begin(), counts.end()) - counts.begin());
  else if (counts[0] == 0)
    throw Error("", quoted(input.cameras[0].id), "", "is the world of the refined calibration (the first camera) and is seen by nobody");

  // Solve in the anchor camera's frame.
  const Rig W = toCameraWorld(input, anchor);
  const Camera& A = input.cameras[anchor];
  for (auto& X : points) X = A.R * X + A.t;

  int free = kBundleRotation | kBundleTranslation;
  if (o.refine != RefinedParameters::Extrinsics) free |= kBundleFocal;
  if (o.refine == RefinedParameters::Intrinsics) free |= kBundlePrincipal | kBundleRadial;
  std::vector<BundleCamera> cams(n);
  r.cameras.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    CameraRefinement& cr = r.cameras[c];
    cr.camera = input.cameras[c].id;
    cr.observations = counts[c];
    cr.coverage = coverageOf(input.cameras[c], pixels[c]);
    cams[c].camera = W.cameras[c];
    cams[c].refine = free;
    if (c == anchor) {
      cams[c].refine &= ~(kBundleRotation | kBundleTranslation);
      cr.gauge = true;
      cr.held = cams[c].refine == 0;
    }
    if (counts[c] == 0) {
      cams[c].refine = 0;
      cr.held = true;
      r.warnings.push_back({"unobserved", cr.camera, "seen by nobody: kept as it was"});
    } else if (counts[c] < o.minObservations) {
      cams[c].refine = 0;
      cr.held = true;
      r.warnings.push_back({"few-observations", cr.camera,
                            std::to_string(counts[c]) + " observations (fewer than " + std::to_string(o.minObservations) +
                                "): kept as it was"});
    } else if (c != anchor && collinear(principalSpread(seen[c]))) {
      cams[c].refine = 0;
      cr.held = true;
      r.warnings.push_back({"collinear-view", cr.camera, "sees joints on a line only: kept as it was"});
    }
  }
  // The scale's gauge during the solve: the largest coordinate of the translation of the refined
  // camera farthest from the anchor.
  int scaleCamera = -1;
  for (std::size_t c = 0; c < n; ++c)
    if (c != anchor && (cams[c].refine & kBundleTranslation) &&
        (scaleCamera < 0 || W.cameras[c].t.norm() > W.cameras[static_cast<std::size_t>(scaleCamera)].t.norm()))
      scaleCamera = static_cast<int>(c);
  if (scaleCamera >= 0) {
    Eigen::Index axis = 0;
    W.cameras[static_cast<std::size_t>(scaleCamera)].t.cwiseAbs().maxCoeff(&axis);
    cams[static_cast<std::size_t>(scaleCamera)].fixedTranslationAxis = static_cast<int>(axis);
  }

  std::vector<BundleObservation> obs;
  obs.reserve(static_cast<std::size_t>(r.observations));
  for (std::size_t i = 0; i < tracks.size(); ++i)
    for (const Observation& v : tracks[i].views)
      obs.push_back({static_cast<int>(v.camera), static_cast<int>(i), v.pixel, v.weight});

  BundleSolveOptions so;
  so.loss = o.loss;
  so.lossScalePx = o.lossScalePx;
  so.maxIterations = o.maxIterations;
  so.threads = o.threads;
  so.covariance = true;
  so.progress.cancel = o.progress.cancel;
  // The solve is the middle third of the work; its label counts the iterations.
  so.progress.report = [&o](std::size_t, std::size_t, const std::string& label) { o.progress(1, 3, label); };
  o.progress(1, 3, "solving");
  bool anyFree = false;
  for (const auto& c : cams) anyFree = anyFree || c.refine != 0;
  if (anyFree) {
    r.solve = solveBundle(cams, points, obs, so);
    if (r.solve.status == BundleStatus::Stopped) throw Cancelled();
  } else {
    r.solve.status = BundleStatus::Converged;
    r.solve.message = "nothing to refine: every camera is held";
  }
  o.progress.throwIfCancelled();

  // The original's scale: the mean distance of the other cameras from the anchor, unless held
  // cameras with observations already tie the solution to it.
  bool heldTies = false;
  double before = 0, after = 0;
  for (std::size_t c = 0; c < n; ++c) {
    if (c == anchor || counts[c] == 0) continue;
    if (cams[c].refine == 0) heldTies = true;
    before += W.cameras[c].centre().norm();
    after += cams[c].camera.centre().norm();
  }
  if (!(before > 1e-9)) throw Error("", "", "", "the cameras' centres coincide: the calibration has no scale to keep");
  if (!heldTies) {
    if (!(after > 1e-9)) throw Error("", "", "", "the refined cameras' centres collapsed onto the first one: no scale");
    r.scale = before / after;
    for (auto& c : cams) c.camera.t *= r.scale;
    for (auto& X : points) X *= r.scale;
  }

  Rig refined = W;
  for (std::size_t c = 0; c < n; ++c) refined.cameras[c] = cams[c].camera;
  double sigmaScale = r.scale;
  if (o.world == RefinementWorld::FirstCamera) {
    r.original = toCameraWorld(input, 0);
    r.rig = refined;  // anchor 0: already the first camera's frame
    r.rig.world = WorldFrame::FirstCamera;
  } else {
    const Similarity3 S = alignRigs(refined, input);
    r.rig = transformRig(refined, S);
    r.rig.world = input.world;
    r.original = input;
    for (auto& X : points) X = S.apply(X);
    sigmaScale *= S.scale;
  }
  r.points = points;
  o.progress(2, 3, "measuring");

  const TrackErrors eb = measureTracks(input, tracks), ea = measureTracks(r.rig, tracks);
  r.heightBefore = median(peopleHeights(input, tracks));
  r.heightAfter = median(peopleHeights(r.rig, tracks));
  r.before = reprojectionStats(eb.all);
  r.after = reprojectionStats(ea.all);
  const std::vector<CameraMove> moves = cameraMoves(r.original, r.rig);
  for (std::size_t c = 0; c < n; ++c) {
    CameraRefinement& cr = r.cameras[c];
    cr.before = reprojectionStats(eb.perCamera[c]);
    cr.after = reprojectionStats(ea.perCamera[c]);
    cr.move = moves[c];
    if (r.solve.covarianceOk && c < r.solve.sigma.size() && !cr.held && !cr.gauge) {
      const auto& s = r.solve.sigma[c];
      cr.sigmaKnown = true;
      cr.centreSigmaMetres = sigmaScale * std::max({s[0], s[1], s[2]});
      cr.rotationSigmaDegrees = kDegrees * std::max({s[3], s[4], s[5]});
    }
    if (cr.held || counts[c] == 0) continue;
    std::vector<std::string> why;
    if (counts[c] < o.warnObservations)
      why.push_back(std::to_string(counts[c]) + " observations (fewer than " + std::to_string(o.warnObservations) + ")");
    if (cr.coverage < o.minCoverage)
      why.push_back("its observations cover " + format("%.1f", 100 * cr.coverage) + " % of the image");
    if (cr.sigmaKnown && cr.centreSigmaMetres > o.warnCentreSigmaMetres)
      why.push_back("its centre is known to " + format("%.1f", 100 * cr.centreSigmaMetres) + " cm (one standard deviation)");
    if (cr.sigmaKnown && cr.rotationSigmaDegrees > o.warnRotationSigmaDegrees)
      why.push_back("its rotation is known to " + format("%.2f", cr.rotationSigmaDegrees) + " degrees");
    if (!why.empty()) {
      std::string m;
      for (const auto& w : why) m += (m.empty() ? "" : "; ") + w;
      r.warnings.push_back({"barely-constrained", cr.camera, m});
    }
    if (std::isfinite(cr.before.medianPx) && cr.after.medianPx > 1.05 * cr.before.medianPx + 0.05)
      r.warnings.push_back({"worse", cr.camera,
                            "reprojects worse after the refinement (median " + format("%.2f", cr.before.medianPx) + " -> " +
                                format("%.2f", cr.after.medianPx) + " px)"});
  }
  for (int j = 0; j < kJointCount; ++j) {
    if (eb.perJoint[static_cast<std::size_t>(j)].empty() && ea.perJoint[static_cast<std::size_t>(j)].empty()) continue;
    r.joints.push_back({j, reprojectionStats(eb.perJoint[static_cast<std::size_t>(j)]),
                        reprojectionStats(ea.perJoint[static_cast<std::size_t>(j)])});
  }
  if (r.solve.status == BundleStatus::NoConvergence)
    r.warnings.push_back({"not-converged", "", "the solve stopped after " + std::to_string(r.solve.iterations) +
                                                   " iterations without converging: " + r.solve.message});
  if (r.solve.status == BundleStatus::Failed)
    throw Error("", "", "", "the bundle adjustment failed: " + r.solve.message);
  if (o.refine != RefinedParameters::Extrinsics && !(spread[2] > 0.02 * spread[0]))
    r.warnings.push_back({"planar-points", "",
                          "the people's joints lie nearly in a plane: focal lengths and distances are hard to tell apart"});
  o.progress(3, 3, "done");
  return r;
}

Json rigRefinementToJson(const RigRefinement& r) {
  Json j = {{"schema", "mvreid.calibration_refinement"},
            {"version", 1},
            {"refine", refinedParametersName(r.options.refine)},
            {"loss", robustLossName(r.options.loss)},
            {"loss_scale_px", r.options.lossScalePx},
            {"confidence_weights", r.options.confidenceWeights},
            {"world", r.options.world == RefinementWorld::FirstCamera ? "first-camera" : "dataset"},
            {"joints", r.tracks},
            {"observations", r.observations},
            {"scale", r.scale},
            {"person_height_m", {{"before", std::isfinite(r.heightBefore) ? Json(r.heightBefore) : Json(nullptr)},
                                 {"after", std::isfinite(r.heightAfter) ? Json(r.heightAfter) : Json(nullptr)}}},
            {"before", statsJson(r.before)},
            {"after", statsJson(r.after)}};
  const char* status[] = {"converged", "no-convergence", "stopped", "failed"};
  j["solve"] = {{"status", status[static_cast<int>(r.solve.status)]},
                {"iterations", r.solve.iterations},
                {"initial_cost", r.solve.initialCost},
                {"final_cost", r.solve.finalCost},
                {"message", r.solve.message}};
  Json cams = Json::array();
  for (const CameraRefinement& c : r.cameras) {
    Json cj = {{"camera", c.camera},          {"observations", c.observations},
               {"coverage", c.coverage},      {"held", c.held},
               {"gauge", c.gauge},            {"before", statsJson(c.before)},
               {"after", statsJson(c.after)}, {"moved_cm", 100 * c.move.centreMetres},
               {"rotated_deg", c.move.rotationDegrees}, {"focal_percent", c.move.focalPercent}};
    if (c.sigmaKnown) {
      cj["centre_sigma_cm"] = 100 * c.centreSigmaMetres;
      cj["rotation_sigma_deg"] = c.rotationSigmaDegrees;
    }
    cams.push_back(std::move(cj));
  }
  j["cameras"] = std::move(cams);
  Json joints = Json::array();
  for (const JointRefinement& jr : r.joints)
    joints.push_back({{"joint", std::string(jointName(jr.joint))}, {"before", statsJson(jr.before)}, {"after", statsJson(jr.after)}});
  j["per_joint"] = std::move(joints);
  Json warnings = Json::array();
  for (const RefinementWarning& w : r.warnings) warnings.push_back({{"code", w.code}, {"camera", w.camera}, {"message", w.message}});
  j["warnings"] = std::move(warnings);
  return j;
}

std::string rigRefinementText(const RigRefinement& r) {
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line, "Refined %s of %zu cameras from %d joints (%d observations); world: %s; loss %s %.1f px\n",
                refinedParametersName(r.options.refine).c_str(), r.cameras.size(), r.tracks, r.observations,
                r.options.world == RefinementWorld::FirstCamera ? "first camera" : "the dataset's",
                robustLossName(r.options.loss).c_str(), r.options.lossScalePx);
  s += line;
  const char* status[] = {"converged", "did not converge", "stopped", "failed"};
  std::snprintf(line, sizeof line, "Solve: %s after %d iterations (cost %.6g -> %.6g); scale kept x%.6f\n",
                status[static_cast<int>(r.solve.status)], r.solve.iterations, r.solve.initialCost, r.solve.finalCost,
                r.scale);
  s += line;
  s += "Reprojection error, px (median/p90)   before " + statsText(r.before) + "   after " + statsText(r.after) + "\n";
  if (std::isfinite(r.heightBefore)) {
    std::snprintf(line, sizeof line, "People's median height (head to ankles): %.3f m before, %.3f m after\n", r.heightBefore,
                  r.heightAfter);
    s += line;
  }
  s += "\n";
  s += "camera        obs  cover  before        after         moved cm    deg  focal %  sigma cm   deg\n";
  for (const CameraRefinement& c : r.cameras) {
    std::string sigma = c.gauge ? "  (world)" : c.held ? "   (held)" : "";
    if (c.sigmaKnown) sigma = format("%9.2f", 100 * c.centreSigmaMetres) + format("%6.3f", c.rotationSigmaDegrees);
    std::snprintf(line, sizeof line, "%-12s %5d %5.0f%%  %s %s %8.2f %6.3f %+7.2f %s\n", c.camera.c_str(), c.observations,
                  100 * c.coverage, statsText(c.before).c_str(), statsText(c.after).c_str(), 100 * c.move.centreMetres,
                  c.move.rotationDegrees, c.move.focalPercent, sigma.c_str());
    s += line;
  }
  s += "\njoint             obs  before        after\n";
  for (const JointRefinement& j : r.joints) {
    std::snprintf(line, sizeof line, "%-15s %5d  %s %s\n", std::string(jointName(j.joint)).c_str(), j.before.count,
                  statsText(j.before).c_str(), statsText(j.after).c_str());
    s += line;
  }
  if (!r.warnings.empty()) {
    s += "\nwarnings:\n";
    for (const RefinementWarning& w : r.warnings)
      s += "  " + w.code + (w.camera.empty() ? "" : " " + w.camera) + ": " + w.message + "\n";
  }
  return s;
}

}  // namespace mvreid
