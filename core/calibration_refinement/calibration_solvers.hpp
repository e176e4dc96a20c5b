#pragma once
// The calibration solvers of the plugin libmvreid_calibration_solvers.so (calibration_solvers_abi.h),
// loaded on first use: the bundle adjustment (Ceres Solver) and the relative pose of two views
// (OpenCV's five-point solver). Throws Error naming the plugin when it cannot be loaded.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/camera.hpp"
#include "util/progress.hpp"

namespace mvreid {

// What the bundle adjustment may change in a camera (flags, or-ed).
enum BundleParameter : int {
  kBundleRotation = 1,
  kBundleTranslation = 2,
  kBundleFocal = 4,      // fx, fy (and skew) by one factor
  kBundlePrincipal = 8,  // cx, cy
  kBundleRadial = 16,    // k1, k2
};

struct BundleCamera {
  Camera camera;
  int refine = 0;                 // BundleParameter flags; 0 holds the camera
  int fixedTranslationAxis = -1;  // a coordinate of t held (scale gauge), or -1
};

struct BundleObservation {
  int camera = 0;
  int point = 0;
  Eigen::Vector2d pixel;  // distorted, as in the image
  double weight = 1.0;
};

enum class RobustLoss { Squared, Huber, Cauchy };

struct BundleSolveOptions {
  RobustLoss loss = RobustLoss::Huber;
  double lossScalePx = 4.0;
  int maxIterations = 200;
  double functionTolerance = 1e-10, gradientTolerance = 1e-12, parameterTolerance = 1e-10;
  int threads = 1;
  bool covariance = false;  // the cameras' standard deviations (BundleSolveSummary::sigma)
  Progress progress;        // (iteration, maxIterations, "iteration N"); cancel stops the solve
};

enum class BundleStatus { Converged, NoConvergence, Stopped, Failed };

struct BundleSolveSummary {
  BundleStatus status = BundleStatus::Failed;
  int iterations = 0;
  double initialCost = 0, finalCost = 0;  // half the sum of weighted robustified squared errors
  std::string message;
  bool covarianceOk = false;
  // Per camera: standard deviations of the centre (x, y, z, world unit) and of the rotation
  // (radians about the camera's axes); zeros for cameras held.
  std::vector<std::array<double, 6>> sigma;
};

// Solves cameras and points in place. Throws Error when the plugin is missing or refuses the
// problem; a cancel is reported as status Stopped (cameras and points as they were).
BundleSolveSummary solveBundle(std::vector<BundleCamera>& cameras, std::vector<Eigen::Vector3d>& points,
                               const std::vector<BundleObservation>& observations, const BundleSolveOptions& options);

struct RelativePose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // x2 = R x1 + t
  Eigen::Vector3d t = Eigen::Vector3d::Zero();      // unit length
  std::vector<bool> inliers;
  int inlierCount = 0;
};

// From correspondences in normalised undistorted coordinates (x/z, y/z); threshold in the same
// units. Throws Error when no essential matrix fits.
RelativePose relativePoseFivePoint(const std::vector<Eigen::Vector2d>& first, const std::vector<Eigen::Vector2d>& second,
                                   double threshold, double confidence = 0.999);

// The plugin's file, or why it cannot be loaded ("" when it can), for diagnostics and tests.
std::string calibrationSolversProblem();

}  // namespace mvreid
