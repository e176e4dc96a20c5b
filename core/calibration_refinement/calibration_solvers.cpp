#include "calibration_refinement/calibration_solvers.hpp"

#include <mutex>

#include <Eigen/Geometry>

#include "calibration_refinement/calibration_solvers_abi.h"
#include "geometry/rotation.hpp"
#include "util/error.hpp"
#include "util/plugin_library.hpp"

namespace mvreid {
namespace {

struct Plugin {
  int (*abi)() = nullptr;
  int (*bundle)(mvreid_ba_camera*, int, double*, int, const mvreid_ba_observation*, int, const mvreid_ba_options*,
                mvreid_ba_summary*, double*, char*, size_t) = nullptr;
  int (*relative)(const double*, const double*, int, double, double, double*, double*, unsigned char*, int*, char*,
                  size_t) = nullptr;
  std::string problem;  // why it could not be loaded ("" when loaded)
};

const char* kWhat = "the calibration solvers plugin";

Plugin load() {
  Plugin p;
  const PluginLibrary lib = openPluginLibrary(kWhat, "libmvreid_calibration_solvers.so",
                                              "MVREID_CALIBRATION_SOLVERS_PLUGIN", MVREID_CALIBRATION_SOLVERS_BUILD_DIR);
  if (!lib.problem.empty()) {
    p.problem = lib.problem;
    return p;
  }
  p.problem = pluginInterfaceProblem(kWhat, lib,
                                     bindPluginFunction(lib, "mvreid_calibration_solvers_abi", p.abi) &&
                                     bindPluginFunction(lib, "mvreid_calibration_bundle_adjust", p.bundle) &&
                                     bindPluginFunction(lib, "mvreid_calibration_relative_pose", p.relative),
                                     p.abi, MVREID_CALIBRATION_SOLVERS_ABI);
  return p;  // kept loaded for the life of the process
}

const Plugin& loaded() {
  static std::once_flag once;
  static Plugin p;
  std::call_once(once, [] { p = load(); });
  return p;
}

const Plugin& plugin(const std::string& job) {
  const Plugin& p = loaded();
  if (!p.problem.empty()) throw Error("", "", "", job + " needs " + p.problem);
  return p;
}

mvreid_ba_camera toAbi(const BundleCamera& b) {
  mvreid_ba_camera c{};
  const Eigen::Vector4d q = quaternionFromRotation(b.camera.R, QuaternionOrder::WXYZ);
  for (int i = 0; i < 4; ++i) c.quaternion[i] = q[i];
  for (int i = 0; i < 3; ++i) c.translation[i] = b.camera.t[i];
  c.fx = b.camera.K(0, 0);
  c.fy = b.camera.K(1, 1);
  c.cx = b.camera.K(0, 2);
  c.cy = b.camera.K(1, 2);
  c.skew = b.camera.K(0, 1);
  for (std::size_t i = 0; i < b.camera.distortion.size() && i < 14; ++i) c.distortion[i] = b.camera.distortion[i];
  c.refine = b.refine;
  c.fixed_translation_axis = b.fixedTranslationAxis;
  return c;
}

void fromAbi(const mvreid_ba_camera& c, BundleCamera& b) {
  b.camera.R = nearestRotation(rotationFromQuaternion(
      Eigen::Vector4d(c.quaternion[0], c.quaternion[1], c.quaternion[2], c.quaternion[3]), QuaternionOrder::WXYZ));
  b.camera.t = Eigen::Vector3d(c.translation[0], c.translation[1], c.translation[2]);
  b.camera.K(0, 0) = c.fx;
  b.camera.K(1, 1) = c.fy;
  b.camera.K(0, 2) = c.cx;
  b.camera.K(1, 2) = c.cy;
  b.camera.K(0, 1) = c.skew;
  // k1 and k2 may have been refined: a camera without distortion gets them only when they moved.
  if (b.camera.distortion.size() < 2 && (c.distortion[0] != 0.0 || c.distortion[1] != 0.0))
    b.camera.distortion.resize(5, 0.0);
  for (std::size_t i = 0; i < 2 && i < b.camera.distortion.size(); ++i) b.camera.distortion[i] = c.distortion[i];
}

struct IterationReport {
  const BundleSolveOptions* options;
};

int onIteration(void* user, int iteration, double) {
  const BundleSolveOptions& o = *static_cast<IterationReport*>(user)->options;
  o.progress(static_cast<std::size_t>(iteration), static_cast<std::size_t>(o.maxIterations),
             "iteration " + std::to_string(iteration));
  return o.progress.cancelled() ? 0 : 1;
}

}  // namespace

std::string calibrationSolversProblem() { return loaded().problem; }

BundleSolveSummary solveBundle(std::vector<BundleCamera>& cameras, std::vector<Eigen::Vector3d>& points,
                               const std::vector<BundleObservation>& observations, const BundleSolveOptions& options) {
  const Plugin& p = plugin("The bundle adjustment");
  std::vector<mvreid_ba_camera> abiCameras;
  for (const BundleCamera& c : cameras) abiCameras.push_back(toAbi(c));
  std::vector<double> abiPoints;
  abiPoints.reserve(3 * points.size());
  for (const Eigen::Vector3d& X : points) abiPoints.insert(abiPoints.end(), {X.x(), X.y(), X.z()});
  std::vector<mvreid_ba_observation> abiObservations;
  abiObservations.reserve(observations.size());
  for (const BundleObservation& o : observations)
    abiObservations.push_back({o.camera, o.point, o.pixel.x(), o.pixel.y(), o.weight});
  IterationReport report{&options};
  mvreid_ba_options o{};
  o.loss = options.loss == RobustLoss::Huber    ? MVREID_BA_LOSS_HUBER
           : options.loss == RobustLoss::Cauchy ? MVREID_BA_LOSS_CAUCHY
                                                : MVREID_BA_LOSS_SQUARED;
  o.loss_scale = options.lossScalePx;
  o.max_iterations = options.maxIterations;
  o.function_tolerance = options.functionTolerance;
  o.gradient_tolerance = options.gradientTolerance;
  o.parameter_tolerance = options.parameterTolerance;
  o.threads = options.threads;
  o.iteration = &onIteration;
  o.user = &report;
  o.covariance = options.covariance ? 1 : 0;
  mvreid_ba_summary s{};
  std::vector<double> sigma(6 * cameras.size(), 0.0);
  char error[512] = {};
  if (!p.bundle(abiCameras.data(), static_cast<int>(abiCameras.size()), abiPoints.data(), static_cast<int>(points.size()),
                abiObservations.data(), static_cast<int>(abiObservations.size()), &o, &s, sigma.data(), error,
                sizeof error))
    throw Error("", "", "", std::string("the bundle adjustment failed: ") + error);
  BundleSolveSummary out;
  out.status = s.status == MVREID_BA_CONVERGED        ? BundleStatus::Converged
               : s.status == MVREID_BA_NO_CONVERGENCE ? BundleStatus::NoConvergence
               : s.status == MVREID_BA_STOPPED        ? BundleStatus::Stopped
                                                      : BundleStatus::Failed;
  out.iterations = s.iterations;
  out.initialCost = s.initial_cost;
  out.finalCost = s.final_cost;
  out.message = s.message;
  out.covarianceOk = s.covariance_ok != 0;
  if (out.status == BundleStatus::Stopped) return out;
  for (std::size_t i = 0; i < cameras.size(); ++i) fromAbi(abiCameras[i], cameras[i]);
  for (std::size_t i = 0; i < points.size(); ++i)
    points[i] = Eigen::Vector3d(abiPoints[3 * i], abiPoints[3 * i + 1], abiPoints[3 * i + 2]);
  out.sigma.resize(cameras.size());
  for (std::size_t i = 0; i < cameras.size(); ++i)
    for (int k = 0; k < 6; ++k) out.sigma[i][static_cast<std::size_t>(k)] = sigma[6 * i + static_cast<std::size_t>(k)];
  return out;
}

RelativePose relativePoseFivePoint(const std::vector<Eigen::Vector2d>& first, const std::vector<Eigen::Vector2d>& second,
                                   double threshold, double confidence) {
  const Plugin& p = plugin("The relative pose of two cameras");
  if (first.size() != second.size()) throw Error("", "", "", "the two views have different numbers of points");
  std::vector<double> a, b;
  for (std::size_t i = 0; i < first.size(); ++i) {
    a.insert(a.end(), {first[i].x(), first[i].y()});
    b.insert(b.end(), {second[i].x(), second[i].y()});
  }
  double R[9], t[3];
  std::vector<unsigned char> inliers(first.size(), 0);
  int count = 0;
  char error[512] = {};
  if (!p.relative(a.data(), b.data(), static_cast<int>(first.size()), threshold, confidence, R, t, inliers.data(), &count,
                  error, sizeof error))
    throw Error("", "", "", error);
  RelativePose out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.R(r, c) = R[3 * r + c];
    out.t[r] = t[r];
  }
  out.R = nearestRotation(out.R);
  out.inliers.assign(inliers.begin(), inliers.end());
  out.inlierCount = count;
  return out;
}

}  // namespace mvreid
