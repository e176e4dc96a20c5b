#include "calibration_refinement/rig_comparison.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "geometry/rotation.hpp"
#include "util/error.hpp"

namespace mvreid {

Rig transformRig(const Rig& rig, const Similarity3& S) {
  Rig out = rig;
  for (Camera& c : out.cameras) {
    // x = R X + t with X = Q^T (X' - T) / s: x ~ R Q^T X' + s t - R Q^T T (up to the factor 1/s of
    // the whole camera-frame vector, which projection ignores).
    const Eigen::Matrix3d R = c.R * S.rotation.transpose();
    c.t = S.scale * c.t - R * S.translation;
    c.R = nearestRotation(R);
  }
  return out;
}

namespace {

// Each camera's centre and the points one `step` along its x, y and z axes, as columns.
Eigen::Matrix3Xd framePoints(const Rig& rig, double step) {
  Eigen::Matrix3Xd P(3, 4 * rig.cameras.size());
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const Camera& c = rig.cameras[i];
    const Eigen::Vector3d C = c.centre();
    P.col(static_cast<Eigen::Index>(4 * i)) = C;
    for (int k = 0; k < 3; ++k) P.col(static_cast<Eigen::Index>(4 * i + 1 + k)) = C + step * c.R.row(k).transpose();
  }
  return P;
}

double meanBaseline(const Rig& rig) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Camera& c : rig.cameras) mean += c.centre();
  mean /= static_cast<double>(rig.cameras.size());
  double d = 0;
  for (const Camera& c : rig.cameras) d += (c.centre() - mean).norm();
  return d / static_cast<double>(rig.cameras.size());
}

}  // namespace

Similarity3 alignRigs(const Rig& from, const Rig& to) {
  if (from.cameras.size() != to.cameras.size() || from.cameras.empty())
    throw Error("", "", "", "the calibrations to align have different cameras (" + std::to_string(from.cameras.size()) +
                                " and " + std::to_string(to.cameras.size()) + ")");
  for (std::size_t i = 0; i < from.cameras.size(); ++i)
    if (from.cameras[i].id != to.cameras[i].id)
      throw Error("", "camera \"" + from.cameras[i].id + "\"", "", "is camera \"" + to.cameras[i].id + "\" in the other calibration");
  const double stepFrom = meanBaseline(from), stepTo = meanBaseline(to);
  if (!(stepFrom > 1e-9) || !(stepTo > 1e-9))
    throw Error("", "", "", "the cameras' centres coincide: no scale to align the calibrations by");
  const Eigen::Matrix4d T = Eigen::umeyama(framePoints(from, stepFrom), framePoints(to, stepTo), true);
  Similarity3 S;
  const Eigen::Matrix3d sR = T.topLeftCorner<3, 3>();
  S.scale = std::cbrt(sR.determinant());
  S.rotation = sR / S.scale;
  S.translation = T.topRightCorner<3, 1>();
  // The step is part of the fit: the axes' points scale with the baseline, so the fit's scale
  // agrees with the centres' (umeyama fits one scale to all points).
  return S;
}

std::vector<CameraMove> cameraMoves(const Rig& reference, const Rig& moved) {
  std::vector<CameraMove> out;
  for (const Camera& a : reference.cameras) {
    const auto j = moved.indexOf(a.id);
    if (!j) throw Error("", "camera \"" + a.id + "\"", "", "is not in the other calibration");
    const Camera& b = moved.cameras[*j];
    CameraMove m;
    m.camera = a.id;
    m.centreMetres = (b.centre() - a.centre()).norm();
    const Eigen::AngleAxisd d(b.R * a.R.transpose());
    m.rotationDegrees = std::abs(d.angle()) * 180.0 / std::numbers::pi;
    m.focalPercent = 100.0 * (b.K(0, 0) / a.K(0, 0) - 1.0);
    out.push_back(m);
  }
  return out;
}

Rig perturbRig(const Rig& rig, const RigPerturbation& p) {
  Rig out = rig;
  std::mt19937_64 rng(p.seed);
  std::normal_distribution<double> normal;
  auto direction = [&] {
    Eigen::Vector3d v;
    do v = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    while (v.norm() < 1e-6);
    return v.normalized();
  };
  for (std::size_t i = 0; i < out.cameras.size(); ++i) {
    // Drawn for every camera, so that camera i's perturbation does not depend on keepFirstCamera.
    const Eigen::Vector3d axis = direction(), shift = direction();
    const bool longer = rng() % 2 == 0;
    if (i == 0 && p.keepFirstCamera) continue;
    Camera& c = out.cameras[i];
    const Eigen::Vector3d C = c.centre() + p.translationMetres * shift;
    c.R = nearestRotation(Eigen::AngleAxisd(p.rotationDegrees * std::numbers::pi / 180.0, axis).toRotationMatrix() * c.R);
    c.t = -c.R * C;
    const double f = longer ? 1.0 + p.focalFraction : 1.0 - p.focalFraction;
    c.K(0, 0) *= f;
    c.K(1, 1) *= f;
    c.K(0, 1) *= f;
  }
  return out;
}

}  // namespace mvreid
