// libmvreid_calibration_solvers.so: the bundle adjustment of calibration_refinement/ on Ceres
// Solver and OpenCV's five-point relative pose, behind the C interface of
// calibration_refinement/calibration_solvers_abi.h, loaded by
// calibration_refinement/solver_plugin.cpp on first use.
//
// The residual and the rotation's parametrisation are the project's: a camera's rotation is a
// unit quaternion updated on the left by the exponential of a 3-vector (QuaternionLeftManifold
// below); the residual projects a world point through the full OpenCV camera model (radial,
// tangential, thin prism, tilt), as geometry/projection.cpp does, templated for Ceres' automatic
// derivatives.

#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <ceres/ceres.h>
#include <opencv2/calib3d.hpp>

#include "calibration_refinement/calibration_solvers_abi.h"
#include "util/plugin_error.hpp"

using mvreid::guardPluginCall;
using mvreid::reportPluginError;

namespace {

// x = R X for the unit quaternion q = (w, x, y, z) (normalised here, so that a quaternion a few
// rounding steps off unit length still gives a rotation).
template <typename T>
void rotate(const T* q, const T* X, T* out) {
  const T n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const T w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  // v' = v + 2 w (u x v) + 2 u x (u x v), u the vector part.
  const T cx = y * X[2] - z * X[1], cy = z * X[0] - x * X[2], cz = x * X[1] - y * X[0];
  const T ccx = y * cz - z * cy, ccy = z * cx - x * cz, ccz = x * cy - y * cx;
  out[0] = X[0] + T(2) * (w * cx + ccx);
  out[1] = X[1] + T(2) * (w * cy + ccy);
  out[2] = X[2] + T(2) * (w * cz + ccz);
}

// OpenCV's distortion of normalised coordinates with k1, k2 taken from `radial` (they may be
// refined) and the other coefficients constant.
template <typename T>
void distort(const T* radialK12, const double* d, const T& x, const T& y, T& xd, T& yd) {
  const T k1 = radialK12[0], k2 = radialK12[1];
  const double p1 = d[2], p2 = d[3], k3 = d[4], k4 = d[5], k5 = d[6], k6 = d[7];
  const double s1 = d[8], s2 = d[9], s3 = d[10], s4 = d[11], tauX = d[12], tauY = d[13];
  const T r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const T radial = (T(1) + k1 * r2 + k2 * r4 + k3 * r6) / (T(1) + k4 * r2 + k5 * r4 + k6 * r6);
  xd = x * radial + T(2 * p1) * x * y + p2 * (r2 + T(2) * x * x) + s1 * r2 + s2 * r4;
  yd = y * radial + p1 * (r2 + T(2) * y * y) + T(2 * p2) * x * y + s3 * r2 + s4 * r4;
  if (tauX == 0.0 && tauY == 0.0) return;
  // The tilted sensor of geometry/projection.cpp: rot = Ry(tau_y) Rx(tau_x), then the projection
  // back along the tilted plane's normal onto z = 1.
  const double cx = std::cos(tauX), sx = std::sin(tauX), cy = std::cos(tauY), sy = std::sin(tauY);
  const double rot[3][3] = {{cy, sy * sx, -sy * cx}, {0, cx, sx}, {sy, -cy * sx, cy * cx}};
  const double pz[3][3] = {{rot[2][2], 0, -rot[0][2]}, {0, rot[2][2], -rot[1][2]}, {0, 0, 1}};
  double m[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = pz[i][0] * rot[0][j] + pz[i][1] * rot[1][j] + pz[i][2] * rot[2][j];
  const T tx = m[0][0] * xd + m[0][1] * yd + T(m[0][2]);
  const T ty = m[1][0] * xd + m[1][1] * yd + T(m[1][2]);
  const T tz = m[2][0] * xd + m[2][1] * yd + T(m[2][2]);
  xd = tx / tz;
  yd = ty / tz;
}

// The reprojection error of one observation, pixels: blocks quaternion (4), translation (3),
// focal factor (1), principal point (2), k1 k2 (2), point (3).
struct ReprojectionResidual {
  double x, y;          // observed, distorted pixel
  double fx, fy, skew;  // before the focal factor
  double distortion[14];

  template <typename T>
  bool operator()(const T* q, const T* t, const T* focal, const T* principal, const T* radial, const T* X,
                  T* residual) const {
    T xc[3];
    rotate(q, X, xc);
    xc[0] += t[0];
    xc[1] += t[1];
    xc[2] += t[2];
    const T xn = xc[0] / xc[2], yn = xc[1] / xc[2];
    T xd, yd;
    distort(radial, distortion, xn, yn, xd, yd);
    residual[0] = focal[0] * (T(fx) * xd + T(skew) * yd) + principal[0] - T(x);
    residual[1] = focal[0] * T(fy) * yd + principal[1] - T(y);
    return true;
  }
};

// A rotation as a unit quaternion (w, x, y, z) whose tangent space is the rotation vector of a
// change applied on the left: Plus(q, d) = Exp(d) * q, so d is a small rotation about the
// camera's axes (R' = Exp([d]x) R for world-to-camera R).
class QuaternionLeftManifold final : public ceres::Manifold {
public:
  int AmbientSize() const override { return 4; }
  int TangentSize() const override { return 3; }

  bool Plus(const double* q, const double* d, double* out) const override {
    const double angle = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double e[4] = {1, 0, 0, 0};
    if (angle > 0) {
      const double s = std::sin(angle / 2) / angle;
      e[0] = std::cos(angle / 2);
      e[1] = s * d[0];
      e[2] = s * d[1];
      e[3] = s * d[2];
    } else {
      e[1] = d[0] / 2;  // first order, exact at 0
      e[2] = d[1] / 2;
      e[3] = d[2] / 2;
    }
    multiply(e, q, out);
    return true;
  }

  // d(Exp(d) q)/dd at d = 0: 0.5 [0; d] * q, rows w, x, y, z.
  bool PlusJacobian(const double* q, double* J) const override {
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    const double rows[4][3] = {{-x, -y, -z}, {w, z, -y}, {-z, w, x}, {y, -x, w}};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 3; ++c) J[3 * r + c] = 0.5 * rows[r][c];
    return true;
  }

  // Log(y * x^-1): the left change that takes x to y.
  bool Minus(const double* y, const double* x, double* d) const override {
    const double xi[4] = {x[0], -x[1], -x[2], -x[3]};
    double r[4];
    multiply(y, xi, r);
    if (r[0] < 0)
      for (double& v : r) v = -v;
    const double n = std::sqrt(r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
    const double scale = n > 1e-300 ? 2 * std::atan2(n, r[0]) / n : 2.0;
    for (int i = 0; i < 3; ++i) d[i] = scale * r[i + 1];
    return true;
  }

  // d Minus(y, x)/dy at y = x: 2 [-v | w I + [v]x] for x = (w, v).
  bool MinusJacobian(const double* q, double* J) const override {
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    const double rows[3][4] = {{-x, w, -z, y}, {-y, z, w, -x}, {-z, -y, x, w}};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) J[4 * r + c] = 2.0 * rows[r][c];
    return true;
  }

private:
  static void multiply(const double* a, const double* b, double* out) {
    out[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    out[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    out[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    out[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
  }
};

class Callback final : public ceres::IterationCallback {
public:
  explicit Callback(const mvreid_ba_options& o) : options_(o) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (options_.iteration && !options_.iteration(options_.user, s.iteration, s.cost)) {
      stopped = true;
      return ceres::SOLVER_ABORT;
    }
    return ceres::SOLVER_CONTINUE;
  }
  bool stopped = false;

private:
  const mvreid_ba_options& options_;
};

// The free parts of a camera that are not stored as they are in mvreid_ba_camera.
struct CameraBlocks {
  double focal[1] = {1.0};
  double principal[2] = {0, 0};
  double radial[2] = {0, 0};
};

ceres::LossFunction* baseLoss(const mvreid_ba_options& o) {
  switch (o.loss) {
    case MVREID_BA_LOSS_HUBER: return new ceres::HuberLoss(o.loss_scale);
    case MVREID_BA_LOSS_CAUCHY: return new ceres::CauchyLoss(o.loss_scale);
    default: return nullptr;
  }
}

// Standard deviations of the camera's centre C = -R^T t and rotation from the 6x6 covariance of
// (rotation change d, t): C changes by -R^T [t]x d - R^T dt.
void cameraSigma(const mvreid_ba_camera& c, const double* cov, double* sigma) {
  const double w = c.quaternion[0], x = c.quaternion[1], y = c.quaternion[2], z = c.quaternion[3];
  const double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  const double* t = c.translation;
  const double tx[3][3] = {{0, -t[2], t[1]}, {t[2], 0, -t[0]}, {-t[1], t[0], 0}};
  double J[3][6];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double rt = 0;  // (R^T [t]x)_ij
      for (int k = 0; k < 3; ++k) rt += R[k][i] * tx[k][j];
      J[i][j] = -rt;
      J[i][3 + j] = -R[j][i];
    }
  for (int i = 0; i < 3; ++i) {
    double v = 0;
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) v += J[i][a] * cov[6 * a + b] * J[i][b];
    sigma[i] = std::sqrt(std::max(v, 0.0));
    sigma[3 + i] = std::sqrt(std::max(cov[6 * i + i], 0.0));
  }
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int mvreid_calibration_solvers_abi(void) { return MVREID_CALIBRATION_SOLVERS_ABI; }

__attribute__((visibility("default"))) int mvreid_calibration_bundle_adjust(
    mvreid_ba_camera* cameras, int camera_count, double* points, int point_count,
    const mvreid_ba_observation* observations, int observation_count, const mvreid_ba_options* options,
    mvreid_ba_summary* summary, double* camera_sigma, char* error, size_t error_size) {
  return guardPluginCall(error, error_size, [&] {
    const mvreid_ba_options& o = *options;
    std::memset(summary, 0, sizeof *summary);
    std::vector<CameraBlocks> blocks(static_cast<std::size_t>(camera_count));
    for (int c = 0; c < camera_count; ++c) {
      CameraBlocks& b = blocks[static_cast<std::size_t>(c)];
      b.principal[0] = cameras[c].cx;
      b.principal[1] = cameras[c].cy;
      b.radial[0] = cameras[c].distortion[0];
      b.radial[1] = cameras[c].distortion[1];
    }
    ceres::Problem::Options po;
    po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    QuaternionLeftManifold rotation;
    std::vector<std::unique_ptr<ceres::Manifold>> subsets;
    std::vector<bool> used(static_cast<std::size_t>(camera_count), false);
    for (int i = 0; i < observation_count; ++i) {
      const mvreid_ba_observation& ob = observations[i];
      if (ob.camera < 0 || ob.camera >= camera_count || ob.point < 0 || ob.point >= point_count) {
        reportPluginError("an observation refers to a camera or point that does not exist", error, error_size);
        return 0;
      }
      const mvreid_ba_camera& c = cameras[ob.camera];
      CameraBlocks& b = blocks[static_cast<std::size_t>(ob.camera)];
      auto* f = new ReprojectionResidual{ob.x, ob.y, c.fx, c.fy, c.skew, {}};
      std::memcpy(f->distortion, c.distortion, sizeof f->distortion);
      auto* cost = new ceres::AutoDiffCostFunction<ReprojectionResidual, 2, 4, 3, 1, 2, 2, 3>(f);
      ceres::LossFunction* loss = ob.weight == 1.0 ? baseLoss(o)
                                                   : new ceres::ScaledLoss(baseLoss(o), ob.weight, ceres::TAKE_OWNERSHIP);
      problem.AddResidualBlock(cost, loss, cameras[ob.camera].quaternion, cameras[ob.camera].translation, b.focal,
                               b.principal, b.radial, points + 3 * static_cast<std::ptrdiff_t>(ob.point));
      used[static_cast<std::size_t>(ob.camera)] = true;
    }
    for (int c = 0; c < camera_count; ++c) {
      if (!used[static_cast<std::size_t>(c)]) continue;
      mvreid_ba_camera& cam = cameras[c];
      CameraBlocks& b = blocks[static_cast<std::size_t>(c)];
      problem.SetManifold(cam.quaternion, &rotation);
      if (!(cam.refine & MVREID_BA_ROTATION)) problem.SetParameterBlockConstant(cam.quaternion);
      if (!(cam.refine & MVREID_BA_TRANSLATION)) {
        problem.SetParameterBlockConstant(cam.translation);
      } else if (cam.fixed_translation_axis >= 0 && cam.fixed_translation_axis < 3) {
        subsets.push_back(std::make_unique<ceres::SubsetManifold>(3, std::vector<int>{cam.fixed_translation_axis}));
        problem.SetManifold(cam.translation, subsets.back().get());
      }
      if (!(cam.refine & MVREID_BA_FOCAL)) problem.SetParameterBlockConstant(b.focal);
      if (!(cam.refine & MVREID_BA_PRINCIPAL)) problem.SetParameterBlockConstant(b.principal);
      if (!(cam.refine & MVREID_BA_RADIAL)) problem.SetParameterBlockConstant(b.radial);
    }

    ceres::Solver::Options so;
    so.linear_solver_type = camera_count <= 64 ? ceres::DENSE_SCHUR : ceres::SPARSE_SCHUR;
    so.max_num_iterations = o.max_iterations;
    so.function_tolerance = o.function_tolerance;
    so.gradient_tolerance = o.gradient_tolerance;
    so.parameter_tolerance = o.parameter_tolerance;
    so.num_threads = o.threads > 0 ? o.threads : 1;
    so.logging_type = ceres::SILENT;
    so.minimizer_progress_to_stdout = false;
    Callback callback(o);
    so.callbacks.push_back(&callback);
    so.update_state_every_iteration = false;
    ceres::Solver::Summary s;
    ceres::Solve(so, &problem, &s);

    summary->iterations = static_cast<int>(s.iterations.size());
    summary->initial_cost = s.initial_cost;
    summary->final_cost = s.final_cost;
    reportPluginError(s.message.c_str(), summary->message, sizeof summary->message);
    if (callback.stopped)
      summary->status = MVREID_BA_STOPPED;
    else if (s.termination_type == ceres::CONVERGENCE)
      summary->status = MVREID_BA_CONVERGED;
    else if (s.termination_type == ceres::NO_CONVERGENCE)
      summary->status = MVREID_BA_NO_CONVERGENCE;
    else
      summary->status = MVREID_BA_FAILED;

    for (int c = 0; c < camera_count; ++c) {
      mvreid_ba_camera& cam = cameras[c];
      const CameraBlocks& b = blocks[static_cast<std::size_t>(c)];
      const double n = std::sqrt(cam.quaternion[0] * cam.quaternion[0] + cam.quaternion[1] * cam.quaternion[1] +
                                 cam.quaternion[2] * cam.quaternion[2] + cam.quaternion[3] * cam.quaternion[3]);
      for (double& v : cam.quaternion) v /= n;
      cam.fx *= b.focal[0];
      cam.fy *= b.focal[0];
      cam.skew *= b.focal[0];
      cam.cx = b.principal[0];
      cam.cy = b.principal[1];
      cam.distortion[0] = b.radial[0];
      cam.distortion[1] = b.radial[1];
    }

    if (o.covariance && camera_sigma && summary->status != MVREID_BA_STOPPED && summary->status != MVREID_BA_FAILED) {
      ceres::Covariance::Options co;
      co.algorithm_type = ceres::SPARSE_QR;
      co.num_threads = so.num_threads;
      ceres::Covariance covariance(co);
      std::vector<std::pair<const double*, const double*>> pairs;
      std::vector<int> asked;
      for (int c = 0; c < camera_count; ++c) {
        const mvreid_ba_camera& cam = cameras[c];
        if (!used[static_cast<std::size_t>(c)] || problem.IsParameterBlockConstant(cam.quaternion) ||
            problem.IsParameterBlockConstant(cam.translation))
          continue;
        asked.push_back(c);
        pairs.emplace_back(cam.quaternion, cam.quaternion);
        pairs.emplace_back(cam.quaternion, cam.translation);
        pairs.emplace_back(cam.translation, cam.translation);
      }
      // Cameras held get no uncertainty; a gauge left free (rank deficiency) makes Compute fail.
      for (int c = 0; c < camera_count; ++c)
        for (int k = 0; k < 6; ++k) camera_sigma[6 * c + k] = 0.0;
      if (covariance.Compute(pairs, &problem)) {
        summary->covariance_ok = 1;
        for (int c : asked) {
          const mvreid_ba_camera& cam = cameras[c];
          const int tangentT = problem.ParameterBlockTangentSize(cam.translation);
          std::vector<double> full(static_cast<std::size_t>((3 + tangentT) * (3 + tangentT)));
          covariance.GetCovarianceMatrixInTangentSpace({cam.quaternion, cam.translation}, full.data());
          double cov[36] = {};
          // The held coordinate of t (tangent size 2) has no variance: its row and column stay 0.
          std::vector<int> index = {0, 1, 2};
          for (int k = 0; k < 3; ++k)
            if (tangentT == 3 || k != cam.fixed_translation_axis) index.push_back(3 + k);
          const int n = 3 + tangentT;
          for (int a = 0; a < n; ++a)
            for (int b = 0; b < n; ++b) cov[6 * index[a] + index[b]] = full[static_cast<std::size_t>(n * a + b)];
          cameraSigma(cam, cov, camera_sigma + 6 * c);
        }
      }
    }
    return 1;
  });
}

__attribute__((visibility("default"))) int mvreid_calibration_relative_pose(const double* points1, const double* points2,
                                                                           int count, double threshold,
                                                                           double confidence, double* rotation,
                                                                           double* translation, unsigned char* inliers,
                                                                           int* inlier_count, char* error,
                                                                           size_t error_size) {
  return guardPluginCall(error, error_size, [&] {
    if (count < 5) {
      reportPluginError("the five-point solver needs at least 5 correspondences", error, error_size);
      return 0;
    }
    std::vector<cv::Point2d> a(static_cast<std::size_t>(count)), b(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
      a[static_cast<std::size_t>(i)] = {points1[2 * i], points1[2 * i + 1]};
      b[static_cast<std::size_t>(i)] = {points2[2 * i], points2[2 * i + 1]};
    }
    const cv::Mat identity = cv::Mat::eye(3, 3, CV_64F);
    cv::Mat mask;
    const cv::Mat E = cv::findEssentialMat(a, b, identity, cv::RANSAC, confidence, threshold, mask);
    if (E.rows != 3 || E.cols != 3) {
      reportPluginError("no essential matrix fits the correspondences", error, error_size);
      return 0;
    }
    cv::Mat R, t;
    const int kept = cv::recoverPose(E, a, b, identity, R, t, mask);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) rotation[3 * r + c] = R.at<double>(r, c);
      translation[r] = t.at<double>(r);
    }
    for (int i = 0; i < count; ++i) inliers[i] = mask.at<unsigned char>(i) ? 1 : 0;
    *inlier_count = kept;
    return 1;
  });
}

}  // extern "C"
