#include "geometry/projection.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#include <Eigen/LU>

namespace mvreid {

Eigen::Vector2d distortNormalized(const Eigen::Vector2d& xn, const std::vector<double>& d) {
  auto at = [&d](std::size_t i) { return i < d.size() ? d[i] : 0.0; };
  const double k1 = at(0), k2 = at(1), p1 = at(2), p2 = at(3), k3 = at(4), k4 = at(5), k5 = at(6), k6 = at(7);
  const double s1 = at(8), s2 = at(9), s3 = at(10), s4 = at(11), tauX = at(12), tauY = at(13);
  const double x = xn.x(), y = xn.y();
  const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const double radial = (1 + k1 * r2 + k2 * r4 + k3 * r6) / (1 + k4 * r2 + k5 * r4 + k6 * r6);
  const Eigen::Vector2d out(x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x) + s1 * r2 + s2 * r4,
                          y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y + s3 * r2 + s4 * r4);
  if (tauX == 0.0 && tauY == 0.0) return out;
  // A sensor tilted by tau_x about x, then tau_y about y (Scheimpflug cameras): the rays meet the
  // tilted plane, which is projected back along its normal onto z = 1.
  const double cx = std::cos(tauX), sx = std::sin(tauX), cy = std::cos(tauY), sy = std::sin(tauY);
  Eigen::Matrix3d rotX, rotY;
  rotX << 1, 0, 0, 0, cx, sx, 0, -sx, cx;
  rotY << cy, 0, -sy, 0, 1, 0, sy, 0, cy;
  const Eigen::Matrix3d rot = rotY * rotX;
  Eigen::Matrix3d projectZ;
  projectZ << rot(2, 2), 0, -rot(0, 2), 0, rot(2, 2), -rot(1, 2), 0, 0, 1;
  const Eigen::Vector3d tilted = projectZ * rot * Eigen::Vector3d(out.x(), out.y(), 1.0);
  const double w = tilted.z() != 0.0 ? 1.0 / tilted.z() : 1.0;
  return {tilted.x() * w, tilted.y() * w};
}

namespace {

Eigen::Vector2d undistortByNewton(const Eigen::Vector2d& xd, const std::vector<double>& d) {
  // Newton's method on f(x) = distort(x) - xd with a numeric Jacobian: converges in a few
  // steps where OpenCV's fixed-point iteration needs many.
  Eigen::Vector2d x = xd;
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector2d f = distortNormalized(x, d) - xd;
    if (f.norm() < 1e-15) break;
    const double h = 1e-7;
    Eigen::Matrix2d J;
    J.col(0) = (distortNormalized(x + Eigen::Vector2d(h, 0), d) - distortNormalized(x - Eigen::Vector2d(h, 0), d)) / (2 * h);
    J.col(1) = (distortNormalized(x + Eigen::Vector2d(0, h), d) - distortNormalized(x - Eigen::Vector2d(0, h), d)) / (2 * h);
    const double det = J.determinant();
    if (!(std::abs(det) > 1e-12)) break;
    const Eigen::Vector2d step = J.inverse() * f;
    x -= step;
    if (step.norm() < 1e-16) break;
  }
  return x;
}

// Fusion undistorts every observed joint several times (association, the search's rays, each
// triangulation), a dozen distortions each: the answers of this thread's latest undistortions,
// by their exact input bits and distortion model, are kept (a pure function: the same bits out).
class UndistortionMemo {
public:
  bool find(const Eigen::Vector2d& xd, const std::vector<double>& d, Eigen::Vector2d& out) {
    model_ = modelId(d);
    slot_ = &slots_[hash(xd) & (kSlots - 1)];
    if (slot_->model != model_ || std::memcmp(slot_->in, xd.data(), sizeof slot_->in) != 0) return false;
    out = {slot_->out[0], slot_->out[1]};
    return true;
  }
  // After find() missed, for the same input.
  void keep(const Eigen::Vector2d& xd, const Eigen::Vector2d& out) {
    slot_->model = model_;
    std::memcpy(slot_->in, xd.data(), sizeof slot_->in);
    slot_->out[0] = out.x();
    slot_->out[1] = out.y();
  }

private:
  static constexpr std::size_t kSlots = 4096;
  static constexpr std::size_t kModels = 64;
  struct Slot {
    std::uint32_t model = 0;  // 0: empty
    double in[2], out[2];
  };
  std::uint32_t modelId(const std::vector<double>& d) {
    for (std::size_t i = 0; i < models_.size(); ++i)
      if (models_[i] == d) return static_cast<std::uint32_t>(i + 1 + epoch_);
    if (models_.size() == kModels) {  // forget every answer: ids are never reused for another model
      models_.clear();
      epoch_ += kModels;
    }
    models_.push_back(d);
    return static_cast<std::uint32_t>(models_.size() + epoch_);
  }
  std::size_t hash(const Eigen::Vector2d& xd) const {
    std::uint64_t a, b;
    std::memcpy(&a, &xd.x(), sizeof a);
    std::memcpy(&b, &xd.y(), sizeof b);
    std::uint64_t h = (a ^ (b * 0x9E3779B97F4A7C15ULL) ^ (static_cast<std::uint64_t>(model_) << 32)) * 0xBF58476D1CE4E5B9ULL;
    return static_cast<std::size_t>(h >> 40);
  }
  std::vector<Slot> slots_ = std::vector<Slot>(kSlots);
  std::vector<std::vector<double>> models_;
  std::uint32_t epoch_ = 0;
  std::uint32_t model_ = 0;
  Slot* slot_ = nullptr;
};

}  // namespace

Eigen::Vector2d undistortNormalized(const Eigen::Vector2d& xd, const std::vector<double>& d) {
  bool any = false;
  for (double v : d) any = any || v != 0.0;
  if (!any) return xd;
  thread_local UndistortionMemo memo;
  Eigen::Vector2d x;
  if (memo.find(xd, d, x)) return x;
  x = undistortByNewton(xd, d);
  memo.keep(xd, x);
  return x;
}

double depthInCamera(const Camera& camera, const Eigen::Vector3d& X) { return camera.R.row(2).dot(X) + camera.t.z(); }

Eigen::Vector2d projectPointUnchecked(const Camera& camera, const Eigen::Vector3d& X) {
  const Eigen::Vector3d xc = camera.R * X + camera.t;
  Eigen::Vector2d xn(xc.x() / xc.z(), xc.y() / xc.z());
  if (camera.hasDistortion()) xn = distortNormalized(xn, camera.distortion);
  const Eigen::Matrix3d& K = camera.K;
  return {K(0, 0) * xn.x() + K(0, 1) * xn.y() + K(0, 2), K(1, 1) * xn.y() + K(1, 2)};
}

std::optional<Eigen::Vector2d> projectPoint(const Camera& camera, const Eigen::Vector3d& X) {
  if (!(depthInCamera(camera, X) > 1e-9)) return std::nullopt;
  return projectPointUnchecked(camera, X);
}

Eigen::Vector2d pixelToNormalized(const Camera& camera, const Eigen::Vector2d& pixel) {
  const Eigen::Matrix3d& K = camera.K;
  const double yn = (pixel.y() - K(1, 2)) / K(1, 1);
  const double xn = (pixel.x() - K(0, 2) - K(0, 1) * yn) / K(0, 0);
  return undistortNormalized({xn, yn}, camera.distortion);
}

Eigen::Vector3d pixelToRay(const Camera& camera, const Eigen::Vector2d& pixel) {
  const Eigen::Vector2d xn = pixelToNormalized(camera, pixel);
  return Eigen::Vector3d(xn.x(), xn.y(), 1.0).normalized();
}

Eigen::Vector2d undistortPixel(const Camera& camera, const Eigen::Vector2d& pixel) {
  const Eigen::Vector2d xn = pixelToNormalized(camera, pixel);
  const Eigen::Matrix3d& K = camera.K;
  return {K(0, 0) * xn.x() + K(0, 1) * xn.y() + K(0, 2), K(1, 1) * xn.y() + K(1, 2)};
}

}  // namespace mvreid
