#include "synthetic/body_painter.hpp"

#include <algorithm>
#include <numeric>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "geometry/projection.hpp"
#include "synthetic/raster.hpp"

namespace mvreid::synthetic {
namespace {

// Shading: concentric layers, darker outside, highlight shifted toward the light (upper left).
struct Layer {
  double scale, brightness;
};
constexpr Layer kLayers[] = {{1.0, 0.58}, {0.8, 0.76}, {0.58, 0.92}, {0.34, 1.06}};
const Eigen::Vector2d kLight2D = Eigen::Vector2d(-0.45, -0.89).normalized();

double pixelRadius(const Camera& c, double metres, double depth) { return c.K(0, 0) * metres / depth; }

// Draws one primitive into the colour image (shaded, anti-aliased) and its silhouette into the label image.
void drawPrimitive(const Camera& cam, const Primitive& pr, cv::Mat& image, cv::Mat& labels, int label) {
  const cv::Scalar id(label);
  if (pr.kind == Primitive::Limb) {
    const double d0 = depthInCamera(cam, pr.points[0]), d1 = depthInCamera(cam, pr.points[1]);
    if (d0 < 0.1 || d1 < 0.1) return;
    const Eigen::Vector2d a = projectPointUnchecked(cam, pr.points[0]), b = projectPointUnchecked(cam, pr.points[1]);
    const double ra = pixelRadius(cam, pr.r0, d0), rb = pixelRadius(cam, pr.r1, d1);
    fillCapsule(labels, a, b, ra, rb, id, cv::LINE_8);
    for (const Layer& l : kLayers) {
      const Eigen::Vector2d o = kLight2D * (1 - l.scale) * std::min(ra, rb) * 0.6;
      fillCapsule(image, a + o, b + o, ra * l.scale, rb * l.scale, shadedColour(pr.colour, l.brightness), cv::LINE_AA);
    }
    return;
  }
  if (pr.kind == Primitive::Torso) {
    std::vector<Eigen::Vector2d> all;
    for (const auto& X : pr.points) {
      if (depthInCamera(cam, X) < 0.1) return;
      all.push_back(projectPointUnchecked(cam, X));
    }
    auto hull = [](const std::vector<Eigen::Vector2d>& pts) {
      std::vector<cv::Point2f> in, out;
      for (const auto& p : pts) in.emplace_back(float(p.x()), float(p.y()));
      cv::convexHull(in, out);
      std::vector<Eigen::Vector2d> res;
      for (const auto& p : out) res.emplace_back(p.x, p.y);
      return res;
    };
    const std::vector<Eigen::Vector2d> body = hull({all[0], all[1], all[2], all[3]});
    const std::vector<Eigen::Vector2d> pelvis = hull({all[2], all[3], all[4], all[5]});
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const auto& p : body) centre += p;
    centre /= double(body.size());
    const double size = (all[0] - all[3]).norm() * 0.25;
    fillPolygon(labels, body, id, cv::LINE_8);
    auto layered = [&](const std::vector<Eigen::Vector2d>& poly, const cv::Vec3d& colour) {
      for (const Layer& l : kLayers) {
        std::vector<Eigen::Vector2d> shrunk;
        const Eigen::Vector2d o = kLight2D * (1 - l.scale) * size * 0.5;
        for (const auto& p : poly) shrunk.push_back(centre + (p - centre) * (0.35 + 0.65 * l.scale) + o);
        fillPolygon(image, shrunk, shadedColour(colour, l.brightness), cv::LINE_AA);
      }
    };
    layered(body, pr.colour);
    // Trousers over the pelvis, shaded the same way (clipped to the torso outline by construction).
    // Shaded across the body's width only, so the band joins the legs without a seam.
    Eigen::Vector2d pc = Eigen::Vector2d::Zero();
    for (const auto& p : pelvis) pc += p;
    pc /= double(pelvis.size());
    for (const Layer& l : kLayers) {
      std::vector<Eigen::Vector2d> shrunk;
      const Eigen::Vector2d o = kLight2D * (1 - l.scale) * size * 0.3;
      const double s = 0.45 + 0.55 * l.scale;
      for (const auto& p : pelvis) shrunk.push_back(pc + (p - pc) * s + o);
      fillPolygon(image, shrunk, shadedColour(pr.colour2, l.brightness), cv::LINE_AA);
    }
    return;
  }
  // Head: hair all round; the face shows when the person faces the camera.
  const Eigen::Vector3d& c3 = pr.points[0];
  const double depth = depthInCamera(cam, c3);
  if (depth < 0.1) return;
  const Eigen::Vector2d c = projectPointUnchecked(cam, c3);
  const double r = pixelRadius(cam, pr.r0, depth);
  fillDisc(labels, c, r, id, cv::LINE_8);
  for (const Layer& l : kLayers)
    fillDisc(image, c + kLight2D * (1 - l.scale) * r * 0.6, r * l.scale, shadedColour(pr.colour, l.brightness), cv::LINE_AA);
  const Eigen::Vector3d toCamera = (cam.centre() - c3).normalized();
  const double facing = pr.forward.dot(toCamera);
  if (facing > -0.2) {
    const Eigen::Vector3d faceCentre = c3 + pr.forward * 0.3 * pr.r0 - pr.up * 0.18 * pr.r0;
    if (depthInCamera(cam, faceCentre) < 0.1) return;
    const Eigen::Vector2d fc = projectPointUnchecked(cam, faceCentre);
    const double fr = r * (0.55 + 0.25 * std::clamp(facing, 0.0, 1.0));
    for (const Layer& l : kLayers)
      fillDisc(image, fc + kLight2D * (1 - l.scale) * fr * 0.5, fr * l.scale, shadedColour(pr.colour2, l.brightness),
               cv::LINE_AA);
  }
}

}  // namespace

std::vector<Primitive> bodyPrimitives(const PersonSpec& p, const Body& b, int person) {
  const double H = p.height;
  const auto& J = b.skeleton.joints;
  std::vector<Primitive> out;
  auto limb = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& c, double ra, double rc, const cv::Vec3d& colour,
                  std::vector<int> joints) {
    Primitive pr;
    pr.kind = Primitive::Limb;
    pr.person = person;
    pr.points = {a, c};
    pr.r0 = ra * H;
    pr.r1 = rc * H;
    pr.colour = colour;
    pr.joints = std::move(joints);
    out.push_back(std::move(pr));
  };
  using J_ = Joint;
  auto j = [](J_ x) { return static_cast<int>(x); };
  const cv::Vec3d& sleeve = p.shirt;
  const cv::Vec3d& lowerArm = p.longSleeves ? p.shirt : p.skin;
  for (int side = 0; side < 2; ++side) {
    const int sh = side ? j(J_::LeftShoulder) : j(J_::RightShoulder);
    const int el = side ? j(J_::LeftElbow) : j(J_::RightElbow);
    const int wr = side ? j(J_::LeftWrist) : j(J_::RightWrist);
    const int hp = side ? j(J_::LeftHip) : j(J_::RightHip);
    const int kn = side ? j(J_::LeftKnee) : j(J_::RightKnee);
    const int an = side ? j(J_::LeftAnkle) : j(J_::RightAnkle);
    limb(J[sh], J[el], 0.032, 0.026, sleeve, {sh, el});
    limb(J[el], J[wr], 0.025, 0.019, lowerArm, {el, wr});
    limb(J[wr], side ? b.leftHandEnd : b.rightHandEnd, 0.02, 0.016, p.skin, {wr});
    limb(J[hp], J[kn], 0.052, 0.036, p.trousers, {hp, kn});
    limb(J[kn], J[an], 0.035, 0.025, p.trousers, {kn, an});
    limb(J[an], side ? b.leftToe : b.rightToe, 0.022, 0.018, p.shoes, {an});
  }
  limb(J[j(J_::Neck)], b.headCentre, 0.028, 0.028, p.skin, {j(J_::Neck), j(J_::Head)});

  Primitive torso;
  torso.kind = Primitive::Torso;
  torso.person = person;
  const Eigen::Vector3d rs = J[j(J_::RightShoulder)], ls = J[j(J_::LeftShoulder)];
  const Eigen::Vector3d rh = J[j(J_::RightHip)], lh = J[j(J_::LeftHip)];
  const Eigen::Vector3d r = b.right, u = b.up;
  torso.points = {rs + r * 0.03 * H + u * 0.015 * H, ls - r * 0.03 * H + u * 0.015 * H,
                  lh - r * 0.04 * H - u * 0.03 * H, rh + r * 0.04 * H - u * 0.03 * H,
                  // belt line: where the trousers start
                  rh + r * 0.04 * H + u * 0.07 * H, lh - r * 0.04 * H + u * 0.07 * H};
  torso.colour = p.shirt;
  torso.colour2 = p.trousers;
  torso.joints = {j(J_::Neck), j(J_::RightShoulder), j(J_::LeftShoulder), j(J_::RightHip), j(J_::LeftHip)};
  out.push_back(std::move(torso));

  Primitive head;
  head.kind = Primitive::Head;
  head.person = person;
  head.points = {b.headCentre};
  head.r0 = b.headRadius;
  head.colour = p.hair;
  head.colour2 = p.skin;
  head.forward = b.forward;
  head.up = b.up;
  head.joints = {j(J_::Head), j(J_::Neck)};
  out.push_back(std::move(head));
  return out;
}

PaintedView paintPrimitives(const Camera& cam, const std::vector<Primitive>& prims, const cv::Mat& background) {
  PaintedView view{background.clone(), cv::Mat(cam.height, cam.width, CV_16U, cv::Scalar(0))};
  // Farthest primitive first; equal depths keep the primitives' order.
  std::vector<double> depth(prims.size());
  for (std::size_t k = 0; k < prims.size(); ++k) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& X : prims[k].points) centre += X;
    depth[k] = depthInCamera(cam, centre / double(prims[k].points.size()));
  }
  std::vector<std::size_t> order(prims.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] > depth[b]; });
  for (std::size_t k : order) drawPrimitive(cam, prims[k], view.image, view.labels, static_cast<int>(k) + 1);
  return view;
}

}  // namespace mvreid::synthetic
