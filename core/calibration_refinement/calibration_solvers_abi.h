#pragma once
// The C interface of the calibration solvers plugin (libmvreid_calibration_solvers.so,
// calibration_refinement/plugin/): the bundle adjustment on Ceres Solver and the relative pose of
// two views from OpenCV's five-point solver. Ceres (with glog, SuiteSparse, BLAS/LAPACK and the
// Fortran run-time behind it) costs every start of a program that links it about 4-6 ms of CPU,
// and the product does not link OpenCV's calib3d (commit ce8dcdc): in a plugin both are loaded
// only by `calib refine`, `calib from-people` and the studio's Calibration panel.
// Plain C types only; no C++ exception crosses it.

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

// Raised whenever a function, a struct or their meaning changes; the loader refuses another version.
#define MVREID_CALIBRATION_SOLVERS_ABI 1

int mvreid_calibration_solvers_abi(void);

// What of a camera the bundle adjustment may change (mvreid_ba_camera.refine).
#define MVREID_BA_ROTATION 1
#define MVREID_BA_TRANSLATION 2
#define MVREID_BA_FOCAL 4      // fx, fy and the skew by one factor (the aspect ratio kept)
#define MVREID_BA_PRINCIPAL 8  // cx, cy
#define MVREID_BA_RADIAL 16    // k1, k2

// A camera in the project's convention (world-to-camera x = R X + t, OpenCV's distortion model
// with its 14 coefficients, zeros where the camera has none). Read, and written back solved.
typedef struct {
  double quaternion[4];   // R as a unit quaternion w, x, y, z
  double translation[3];  // t
  double fx, fy, cx, cy, skew;
  double distortion[14];
  int refine;                  // MVREID_BA_* flags; 0 holds the camera as it is
  int fixed_translation_axis;  // -1, or the coordinate of t held (the gauge's scale)
} mvreid_ba_camera;

// One 2D observation of a 3D point: distorted pixel, as in the image; weight >= 0 multiplies its
// (robustified) squared error.
typedef struct {
  int camera;
  int point;
  double x, y;
  double weight;
} mvreid_ba_observation;

#define MVREID_BA_LOSS_SQUARED 0
#define MVREID_BA_LOSS_HUBER 1
#define MVREID_BA_LOSS_CAUCHY 2

typedef struct {
  int loss;           // MVREID_BA_LOSS_*
  double loss_scale;  // pixels: where the robust loss starts to give way
  int max_iterations;
  double function_tolerance, gradient_tolerance, parameter_tolerance;
  int threads;
  // Called after every iteration with the cost; returning 0 stops the solve (status 2).
  int (*iteration)(void* user, int iteration, double cost);
  void* user;
  // 1: fill camera_sigma (standard deviations of each camera's centre, x y z in the world's
  // unit, and rotation, 3 radians about the camera's axes) from the solution's covariance.
  int covariance;
} mvreid_ba_options;

#define MVREID_BA_CONVERGED 0
#define MVREID_BA_NO_CONVERGENCE 1
#define MVREID_BA_STOPPED 2
#define MVREID_BA_FAILED 3

typedef struct {
  int status;  // MVREID_BA_*
  int iterations;
  double initial_cost, final_cost;  // sum of the weighted robustified squared errors, halved (Ceres')
  int covariance_ok;                // camera_sigma was filled
  char message[256];                // Ceres' termination message
} mvreid_ba_summary;

// Solves for the cameras (their free parts) and the points (3 doubles each, world) that minimise
// the observations' reprojection errors. 1, or 0 with the reason in `error` (at most error_size
// bytes, terminated). camera_sigma: 6 doubles per camera, or NULL.
int mvreid_calibration_bundle_adjust(mvreid_ba_camera* cameras, int camera_count, double* points, int point_count,
                                     const mvreid_ba_observation* observations, int observation_count,
                                     const mvreid_ba_options* options, mvreid_ba_summary* summary,
                                     double* camera_sigma, char* error, size_t error_size);

// The pose of view 2 relative to view 1 (x2 = R x1 + t, |t| = 1) from `count` correspondences in
// normalised undistorted coordinates (x/z, y/z; 2 doubles each): the essential matrix by the
// five-point solver in RANSAC (cv::findEssentialMat, threshold in normalised units, confidence
// 0-1), then cv::recoverPose. rotation: 9 doubles row-major; inliers: count bytes (1 = inlier
// that recoverPose kept, in front of both views). 1, or 0 with the reason in `error`.
int mvreid_calibration_relative_pose(const double* points1, const double* points2, int count, double threshold,
                                     double confidence, double* rotation, double* translation,
                                     unsigned char* inliers, int* inlier_count, char* error, size_t error_size);

#ifdef __cplusplus
}
#endif
