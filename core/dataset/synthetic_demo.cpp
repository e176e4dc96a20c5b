#include "dataset/synthetic_demo.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "dataset/staged_folder.hpp"
#include "geometry/projection.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;
double deg(double d) { return d * kPi / 180.0; }

// Deterministic generator independent of the standard library's distributions.
class DemoRng {
public:
  explicit DemoRng(std::uint64_t seed) : s_(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double lo = 0.0, double hi = 1.0) {
    return lo + (hi - lo) * (static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0));
  }

private:
  std::uint64_t s_;
};

// --- the room and its cameras ------------------------------------------------------------------
// World: metres, z up, floor z = 0, room centred on the origin.
constexpr double kRoomX = 3.2, kRoomY = 3.0, kRoomHeight = 2.8;

Camera lookAtCamera(const std::string& id, const Eigen::Vector3d& centre, const Eigen::Vector3d& target, double f,
                    double cxOffset, double cyOffset, int width, int height, std::vector<double> distortion) {
  const Eigen::Vector3d forward = (target - centre).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Camera c;
  c.id = id;
  c.width = width;
  c.height = height;
  c.R.row(0) = right.transpose();
  c.R.row(1) = down.transpose();
  c.R.row(2) = forward.transpose();
  c.t = -c.R * centre;
  c.K << f, 0, (width - 1) / 2.0 + cxOffset, 0, f, (height - 1) / 2.0 + cyOffset, 0, 0, 1;
  c.distortion = std::move(distortion);
  return c;
}

Rig demoRig(int width, int height) {
  const double s = width / 640.0;  // keep the field of view if the size changes
  Rig rig;
  rig.world = WorldFrame::Source;
  rig.source = {"synthetic", "world-to-camera R,t; room frame, z up, floor z = 0", "metres", ""};
  rig.cameras.push_back(lookAtCamera("cam1", {-2.9, -2.6, 2.5}, {0.0, 0.0, 0.9}, 480 * s, 3.0, -2.0, width, height, {}));
  rig.cameras.push_back(lookAtCamera("cam2", {2.9, -2.6, 2.4}, {0.0, 0.0, 0.85}, 470 * s, -4.0, 1.5, width, height, {}));
  rig.cameras.push_back(lookAtCamera("cam3", {0.3, 2.8, 2.6}, {0.0, -0.2, 0.9}, 450 * s, 1.0, 3.0, width, height,
                                     {-0.03, 0.004, 0.0, 0.0, 0.0}));
  return rig;
}

// Per-camera illumination: colour cast (BGR gains), overall gain, a side-light gradient and vignetting.
struct Illumination {
  cv::Vec3d cast;
  double gain;
  double gradient;  // brightness change from the left to the right edge
  double vignette;  // darkening at the corners
};

const Illumination& illuminationOf(std::size_t camera) {
  static const Illumination kLights[] = {
      {{0.88, 1.0, 1.08}, 1.0, 0.20, 0.25},   // warm
      {{1.10, 1.0, 0.90}, 0.78, -0.25, 0.35}, // dim and cool
      {{0.95, 1.06, 0.95}, 1.18, 0.10, 0.20}, // bright, slightly green
  };
  return kLights[camera % 3];
}

cv::Mat illuminationMap(const Illumination& light, int width, int height) {
  cv::Mat map(height, width, CV_32FC3);
  const double cx = (width - 1) / 2.0, cy = (height - 1) / 2.0, rmax = std::hypot(cx, cy);
  for (int y = 0; y < height; ++y) {
    auto* row = map.ptr<cv::Vec3f>(y);
    for (int x = 0; x < width; ++x) {
      const double r = std::hypot(x - cx, y - cy) / rmax;
      const double g = light.gain * (1.0 + light.gradient * (x / double(width - 1) - 0.5)) * (1.0 - light.vignette * r * r);
      row[x] = cv::Vec3f(float(g * light.cast[0]), float(g * light.cast[1]), float(g * light.cast[2]));
    }
  }
  return map;
}

// --- drawing primitives (subpixel, anti-aliased) --------------------------------------------------
constexpr int kShift = 4;
constexpr double kScale = 1 << kShift;

cv::Point fixedPoint(const Eigen::Vector2d& p) {
  return {static_cast<int>(std::lround(p.x() * kScale)), static_cast<int>(std::lround(p.y() * kScale))};
}

cv::Scalar toScalar(const cv::Vec3d& bgr, double brightness) {
  return cv::Scalar(std::clamp(bgr[0] * brightness, 0.0, 255.0), std::clamp(bgr[1] * brightness, 0.0, 255.0),
                    std::clamp(bgr[2] * brightness, 0.0, 255.0));
}

void fillPolygon(cv::Mat& image, const std::vector<Eigen::Vector2d>& points, const cv::Scalar& colour, int lineType) {
  std::vector<cv::Point> pts;
  pts.reserve(points.size());
  for (const auto& p : points) pts.push_back(fixedPoint(p));
  cv::fillConvexPoly(image, pts, colour, lineType, kShift);
}

void fillDisc(cv::Mat& image, const Eigen::Vector2d& c, double r, const cv::Scalar& colour, int lineType) {
  cv::circle(image, fixedPoint(c), std::max(1, static_cast<int>(std::lround(r * kScale))), colour, cv::FILLED, lineType,
             kShift);
}

// A tapered limb: trapezoid between two discs.
void fillCapsule(cv::Mat& image, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double ra, double rb,
                 const cv::Scalar& colour, int lineType) {
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  if (len > 1e-6) {
    const Eigen::Vector2d n(-d.y() / len, d.x() / len);
    fillPolygon(image, {a + n * ra, b + n * rb, b - n * rb, a - n * ra}, colour, lineType);
  }
  fillDisc(image, a, ra, colour, lineType);
  fillDisc(image, b, rb, colour, lineType);
}

// Shading: concentric layers, darker outside, highlight shifted toward the light (upper left).
struct Layer {
  double scale, brightness;
};
constexpr Layer kLayers[] = {{1.0, 0.58}, {0.8, 0.76}, {0.58, 0.92}, {0.34, 1.06}};
const Eigen::Vector2d kLight2D = Eigen::Vector2d(-0.45, -0.89).normalized();

// --- people ----------------------------------------------------------------------------------------
struct PersonSpec {
  std::string id, name;
  double height;
  cv::Vec3d shirt, trousers, skin, hair, shoes;  // BGR
  bool longSleeves;
  Eigen::Vector2d centre;  // elliptic path
  double a, b;             // radii
  double direction;        // +1 counter-clockwise, -1 clockwise
  double speed;            // metres per second (mean)
};

std::vector<PersonSpec> demoPeople() {
  return {
      {"p1", "tall, red shirt, dark blue trousers", 1.88, {40, 40, 200}, {95, 45, 25}, {120, 150, 205},
       {30, 40, 60}, {30, 30, 30}, false, {-0.78, -0.52}, 0.52, 0.27, 1, 0.9},
      {"p2", "green long sleeves, beige trousers", 1.76, {60, 165, 50}, {140, 180, 205}, {95, 125, 175},
       {25, 25, 25}, {60, 60, 120}, true, {0.78, -0.52}, 0.52, 0.27, -1, 0.8},
      {"p3", "blue shirt, black trousers", 1.64, {200, 115, 35}, {38, 38, 38}, {140, 170, 220},
       {80, 170, 215}, {200, 200, 200}, false, {-0.78, 0.52}, 0.52, 0.27, 1, 0.75},
      {"p4", "short, yellow shirt, grey trousers", 1.53, {40, 205, 230}, {135, 130, 128}, {85, 115, 155},
       {40, 70, 110}, {20, 20, 90}, true, {0.78, 0.52}, 0.52, 0.27, -1, 0.65},
  };
}

// Position on the person's elliptic path at parameter angle theta.
Eigen::Vector2d pathPoint(const PersonSpec& p, double theta) {
  return p.centre + Eigen::Vector2d(p.a * std::cos(theta), p.b * std::sin(theta));
}

struct PathState {
  Eigen::Vector2d position;
  Eigen::Vector2d heading;  // unit
  double distance;          // metres walked since t = 0 (drives the gait)
};

// The angle advances so that the walking speed is constant along the ellipse (numerically).
struct PathTrack {
  std::vector<double> theta;  // at fine steps
  double step;                // seconds per entry
};

PathTrack trackPath(const PersonSpec& p, double phase, double duration) {
  PathTrack track;
  track.step = 0.01;
  const int n = static_cast<int>(std::ceil(duration / track.step)) + 2;
  track.theta.resize(n);
  double theta = phase;
  for (int i = 0; i < n; ++i) {
    track.theta[i] = theta;
    const double ds = std::hypot(p.a * std::sin(theta), p.b * std::cos(theta));  // |dP/dtheta|
    theta += p.direction * p.speed * track.step / std::max(ds, 1e-3);
  }
  return track;
}

PathState pathState(const PersonSpec& p, const PathTrack& track, double t) {
  const double u = std::clamp(t / track.step, 0.0, double(track.theta.size() - 2));
  const int i = static_cast<int>(u);
  const double w = u - i;
  const double theta = track.theta[i] * (1 - w) + track.theta[i + 1] * w;
  PathState s;
  s.position = pathPoint(p, theta);
  const Eigen::Vector2d d(-p.a * std::sin(theta) * p.direction, p.b * std::cos(theta) * p.direction);
  s.heading = d.normalized();
  s.distance = p.speed * t;
  return s;
}

// The 14 joints of a walking person and the extra points the drawing needs.
struct Body {
  Skeleton3D skeleton;
  Eigen::Vector3d headCentre, forward, up, right;
  Eigen::Vector3d leftHandEnd, rightHandEnd, leftToe, rightToe;
  double headRadius;
};

Body walkingBody(const PersonSpec& p, const PathState& s) {
  const double H = p.height;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d f(s.heading.x(), s.heading.y(), 0.0);
  const Eigen::Vector3d left = up.cross(f);
  const Eigen::Vector3d right = -left;
  const double phase = 2 * kPi * s.distance / (0.74 * H);  // one stride = two steps

  const double thigh = 0.245 * H, shank = 0.245 * H, ankleHeight = 0.04 * H;
  const double hipHalf = 0.062 * H, shoulderHalf = 0.118 * H;
  const double upperArm = 0.17 * H, forearm = 0.155 * H;

  Body body;
  PerJoint<Eigen::Vector3d>& J = body.skeleton.joints;
  const Eigen::Vector3d ground(s.position.x(), s.position.y(), 0.0);
  const Eigen::Vector3d pelvis = ground + up * (ankleHeight + thigh + shank);

  auto leg = [&](int hip, int knee, int ankle, double side, double legPhase) {
    const double flex = deg(22) * std::sin(legPhase);                                  // hip flexion
    const double kneeFlex = deg(6) + deg(48) * std::pow(std::max(0.0, std::cos(legPhase)), 2);  // swing
    J[hip] = pelvis + right * (side * hipHalf);
    const Eigen::Vector3d d1 = -up * std::cos(flex) + f * std::sin(flex);
    const Eigen::Vector3d d2 = -up * std::cos(flex - kneeFlex) + f * std::sin(flex - kneeFlex);
    J[knee] = J[hip] + d1 * thigh;
    J[ankle] = J[knee] + d2 * shank;
  };
  leg(int(Joint::RightHip), int(Joint::RightKnee), int(Joint::RightAnkle), 1.0, phase);
  leg(int(Joint::LeftHip), int(Joint::LeftKnee), int(Joint::LeftAnkle), -1.0, phase + kPi);
  // The lower foot stands on the floor: lift or lower the whole body (the gait's vertical bob).
  const double lowest = std::min(J[int(Joint::RightAnkle)].z(), J[int(Joint::LeftAnkle)].z());
  const double lift = ankleHeight - lowest;
  for (int j : {int(Joint::RightHip), int(Joint::RightKnee), int(Joint::RightAnkle), int(Joint::LeftHip),
                int(Joint::LeftKnee), int(Joint::LeftAnkle)})
    J[j].z() += lift;
  const Eigen::Vector3d spineBase = pelvis + up * lift;
  const Eigen::Vector3d chest = spineBase + up * (0.815 - 0.53) * H + f * 0.01 * H;  // slight forward lean

  J[int(Joint::Neck)] = chest + up * 0.045 * H;
  J[int(Joint::Head)] = J[int(Joint::Neck)] + up * 0.14 * H + f * 0.005 * H;
  body.headRadius = 0.066 * H;
  body.headCentre = J[int(Joint::Neck)] + up * 0.074 * H + f * 0.01 * H;

  auto arm = [&](int shoulder, int elbow, int wrist, double side, double swing, Eigen::Vector3d& handEnd) {
    J[shoulder] = chest + right * (side * shoulderHalf);
    const double bend = deg(12) + deg(25) * std::max(0.0, swing / deg(20));
    const Eigen::Vector3d out = right * side * std::sin(deg(7));
    const Eigen::Vector3d d1 = (-up * std::cos(swing) + f * std::sin(swing) + out).normalized();
    const Eigen::Vector3d d2 = (-up * std::cos(swing + bend) + f * std::sin(swing + bend) + out * 0.5).normalized();
    J[elbow] = J[shoulder] + d1 * upperArm;
    J[wrist] = J[elbow] + d2 * forearm;
    handEnd = J[wrist] + d2 * 0.075 * H;
  };
  // Arms swing against the legs.
  arm(int(Joint::RightShoulder), int(Joint::RightElbow), int(Joint::RightWrist), 1.0, -deg(20) * std::sin(phase),
      body.rightHandEnd);
  arm(int(Joint::LeftShoulder), int(Joint::LeftElbow), int(Joint::LeftWrist), -1.0, deg(20) * std::sin(phase),
      body.leftHandEnd);

  body.rightToe = J[int(Joint::RightAnkle)] + f * 0.11 * H - up * 0.025 * H;
  body.leftToe = J[int(Joint::LeftAnkle)] + f * 0.11 * H - up * 0.025 * H;
  body.forward = f;
  body.up = up;
  body.right = right;
  body.skeleton.valid.fill(true);
  return body;
}

// One drawable piece of a person, with the joints it contains (for the visibility test).
struct Primitive {
  enum Kind { Limb, Torso, Head } kind = Limb;
  int person = 0;
  std::vector<Eigen::Vector3d> points;  // Limb: 2 ends; Torso: corners; Head: centre
  double r0 = 0, r1 = 0;                // metres: limb end radii, head radius
  cv::Vec3d colour, colour2;            // Torso: shirt, trousers; Head: hair, skin
  std::vector<int> joints;
  Eigen::Vector3d forward = Eigen::Vector3d::Zero(), up = Eigen::Vector3d::UnitZ();
  double depth = 0;  // per view
};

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
      fillCapsule(image, a + o, b + o, ra * l.scale, rb * l.scale, toScalar(pr.colour, l.brightness), cv::LINE_AA);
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
        fillPolygon(image, shrunk, toScalar(colour, l.brightness), cv::LINE_AA);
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
      fillPolygon(image, shrunk, toScalar(pr.colour2, l.brightness), cv::LINE_AA);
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
    fillDisc(image, c + kLight2D * (1 - l.scale) * r * 0.6, r * l.scale, toScalar(pr.colour, l.brightness), cv::LINE_AA);
  const Eigen::Vector3d toCamera = (cam.centre() - c3).normalized();
  const double facing = pr.forward.dot(toCamera);
  if (facing > -0.2) {
    const Eigen::Vector3d faceCentre = c3 + pr.forward * 0.3 * pr.r0 - pr.up * 0.18 * pr.r0;
    if (depthInCamera(cam, faceCentre) < 0.1) return;
    const Eigen::Vector2d fc = projectPointUnchecked(cam, faceCentre);
    const double fr = r * (0.55 + 0.25 * std::clamp(facing, 0.0, 1.0));
    for (const Layer& l : kLayers)
      fillDisc(image, fc + kLight2D * (1 - l.scale) * fr * 0.5, fr * l.scale, toScalar(pr.colour2, l.brightness),
               cv::LINE_AA);
  }
}

// --- the room ------------------------------------------------------------------------------------------
struct Quad {
  std::array<Eigen::Vector3d, 4> corners;
  cv::Vec3d colour;
};

// Floor tiles with grout, four painted walls with panels, skirting, a rail and a few posters and a door.
std::vector<Quad> roomQuads(DemoRng& rng) {
  std::vector<Quad> quads;
  const double tile = 0.4, grout = 0.012;
  const cv::Vec3d tileA(150, 170, 185), tileB(95, 115, 135), groutColour(70, 75, 80);
  for (double x = -kRoomX; x < kRoomX - 1e-9; x += tile) {
    for (double y = -kRoomY; y < kRoomY - 1e-9; y += tile) {
      const double x1 = std::min(x + tile, kRoomX), y1 = std::min(y + tile, kRoomY);
      quads.push_back({{{{x, y, 0}, {x1, y, 0}, {x1, y1, 0}, {x, y1, 0}}}, groutColour});
      const bool checker = (static_cast<int>(std::floor(x / tile + 100)) + static_cast<int>(std::floor(y / tile + 100))) % 2;
      const double jitter = rng.uniform(0.88, 1.12);
      const double r2 = x * x + y * y;  // the ceiling light makes the middle brighter
      const double light = 0.75 + 0.3 * std::exp(-r2 / 6.0);
      const cv::Vec3d c = (checker ? tileA : tileB) * (jitter * light);
      quads.push_back({{{{x + grout, y + grout, 0.001}, {x1 - grout, y + grout, 0.001}, {x1 - grout, y1 - grout, 0.001},
                         {x + grout, y1 - grout, 0.001}}},
                       c});
    }
  }
  // Walls: (origin, direction along the wall, length), colour.
  struct Wall {
    Eigen::Vector3d origin, along;
    double length;
    cv::Vec3d colour;
  };
  const Wall walls[] = {
      {{-kRoomX, -kRoomY, 0}, {1, 0, 0}, 2 * kRoomX, {170, 200, 215}},  // cream
      {{kRoomX, -kRoomY, 0}, {0, 1, 0}, 2 * kRoomY, {210, 185, 150}},   // light blue
      {{kRoomX, kRoomY, 0}, {-1, 0, 0}, 2 * kRoomX, {160, 205, 170}},   // light green
      {{-kRoomX, kRoomY, 0}, {0, -1, 0}, 2 * kRoomY, {150, 165, 215}},  // salmon
  };
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  for (const Wall& w : walls) {
    const double panel = 0.5, band = 0.35;
    for (double s = 0; s < w.length - 1e-9; s += panel) {
      const double s1 = std::min(s + panel, w.length);
      const double shade = (static_cast<int>(s / panel) % 2) ? 0.93 : 1.0;
      for (double h = 0; h < kRoomHeight - 1e-9; h += band) {
        const double h1 = std::min(h + band, kRoomHeight);
        cv::Vec3d c = w.colour * (shade * (0.8 + 0.2 * h / kRoomHeight) * rng.uniform(0.97, 1.03));
        if (h < 0.12) c = cv::Vec3d(50, 60, 75);             // skirting board
        if (h < 1.05 && h1 > 0.95) c = w.colour * 0.6;        // rail
        quads.push_back({{{w.origin + w.along * s + up * h, w.origin + w.along * s1 + up * h,
                           w.origin + w.along * s1 + up * h1, w.origin + w.along * s + up * h1}},
                         c});
      }
    }
    // Posters, slightly off the wall so they are drawn over it.
    const Eigen::Vector3d inward = up.cross(w.along);
    const int posters = 2 + static_cast<int>(rng.uniform(0, 2));
    for (int i = 0; i < posters; ++i) {
      const double width = rng.uniform(0.4, 0.9), height = rng.uniform(0.5, 0.9);
      const double s = rng.uniform(0.3, w.length - width - 0.3), h = rng.uniform(1.2, 2.5 - height);
      const cv::Vec3d colour(rng.uniform(30, 230), rng.uniform(30, 230), rng.uniform(30, 230));
      const Eigen::Vector3d o = w.origin + inward * 0.005;
      quads.push_back({{{o + w.along * s + up * h, o + w.along * (s + width) + up * h,
                         o + w.along * (s + width) + up * (h + height), o + w.along * s + up * (h + height)}},
                       colour});
      const double m = 0.06;  // a lighter inner picture
      const Eigen::Vector3d o2 = o + inward * 0.002;
      quads.push_back({{{o2 + w.along * (s + m) + up * (h + m), o2 + w.along * (s + width - m) + up * (h + m),
                         o2 + w.along * (s + width - m) + up * (h + height - m),
                         o2 + w.along * (s + m) + up * (h + height - m)}},
                       cv::Vec3d(255, 255, 255) - colour * 0.5});
    }
  }
  return quads;
}

cv::Mat renderRoom(const Camera& cam, const std::vector<Quad>& quads) {
  cv::Mat image(cam.height, cam.width, CV_8UC3, cv::Scalar(200, 200, 200));  // ceiling
  // A convex room seen from inside never occludes itself: draw in creation order (tiles before grout
  // fill, posters after their wall) and skip what is behind or too close to the camera.
  for (const Quad& q : quads) {
    std::vector<Eigen::Vector2d> pts;
    bool ok = true;
    for (const auto& X : q.corners) {
      if (depthInCamera(cam, X) < 0.05) {
        ok = false;
        break;
      }
      pts.push_back(projectPointUnchecked(cam, X));
    }
    if (!ok) continue;
    fillPolygon(image, pts, toScalar(q.colour, 1.0), cv::LINE_AA);
  }
  return image;
}

double minimumClearance(const std::vector<PersonSpec>& people, const std::vector<PathTrack>& tracks, double duration) {
  double clearance = 1e9;
  for (double t = 0; t <= duration + 1e-9; t += 0.05)
    for (std::size_t i = 0; i < people.size(); ++i)
      for (std::size_t k = i + 1; k < people.size(); ++k)
        clearance = std::min(clearance, (pathState(people[i], tracks[i], t).position -
                                         pathState(people[k], tracks[k], t).position).norm());
  return clearance;
}

// Each person walks an oval in its own quarter of the room (ovals at least 0.5 m apart).
// Chooses where on its path each person starts, and how fast and which way round it walks, so
// that nobody walks through anybody else (people still pass close and occlude each other).
std::vector<PathTrack> choosePaths(std::vector<PersonSpec>& people, double duration, DemoRng& rng) {
  const std::vector<PersonSpec> base = people;
  std::vector<PersonSpec> best = people;
  std::vector<PathTrack> bestTracks;
  double bestClearance = -1;
  for (int attempt = 0; attempt < 400; ++attempt) {
    std::vector<PersonSpec> trial = base;
    std::vector<PathTrack> tracks;
    for (PersonSpec& p : trial) {
      p.speed *= rng.uniform(0.85, 1.15);
      if (rng.uniform() < 0.5) p.direction = -p.direction;
      tracks.push_back(trackPath(p, rng.uniform(0, 2 * kPi), duration));
    }
    const double clearance = minimumClearance(trial, tracks, duration);
    if (clearance > bestClearance) {
      bestClearance = clearance;
      best = trial;
      bestTracks = tracks;
    }
    if (clearance > 0.7) break;
  }
  people = best;
  return bestTracks;
}

}  // namespace

DemoScene generateDemoScene(const DemoOptions& options, const Progress& progress) {
  if (options.framesets <= 0) throw Error("", "", "framesets", "must be positive");
  if (!(options.rate > 0)) throw Error("", "", "rate", "must be positive");
  if (options.width < 64 || options.height < 48) throw Error("", "", "size", "image too small");
  DemoRng rng(options.seed);
  DemoScene scene;
  Dataset& d = scene.dataset;
  d.name = "mvreid synthetic demo (seed " + std::to_string(options.seed) + ")";
  d.synthetic = kSyntheticDemoLabel;
  d.source = "mvreid demo --seed " + std::to_string(options.seed);
  d.rig = demoRig(options.width, options.height);
  d.cameras = d.rig.ids();
  d.extra["demo"] = {{"seed", options.seed}, {"rate", options.rate}, {"framesets", options.framesets},
                     {"world", "room frame: metres, z up, floor z = 0"}};

  std::vector<PersonSpec> people = demoPeople();
  for (const PersonSpec& p : people) d.persons.push_back({p.id, p.name});
  const double duration = (options.framesets - 1) / options.rate;
  const std::vector<PathTrack> tracks = choosePaths(people, duration, rng);
  d.extra["demo"]["clearance"] = minimumClearance(people, tracks, duration);

  const std::vector<Quad> room = roomQuads(rng);
  std::vector<cv::Mat> backgrounds, lights;
  for (std::size_t c = 0; c < d.rig.cameras.size(); ++c) {
    backgrounds.push_back(renderRoom(d.rig.cameras[c], room));
    lights.push_back(illuminationMap(illuminationOf(c), options.width, options.height));
  }
  scene.annotations.source = std::string("ground truth (") + kSyntheticDemoLabel + ")";
  scene.truth.source = kSyntheticDemoLabel;
  cv::RNG noise(static_cast<std::uint64_t>(options.seed * 2654435761ull + 17));

  for (int f = 0; f < options.framesets; ++f) {
    progress.throwIfCancelled();
    progress(static_cast<std::size_t>(f), static_cast<std::size_t>(options.framesets), "rendering");
    const double t = f / options.rate;
    FrameSet set;
    set.index = f;
    set.timestamp = t;
    std::vector<Primitive> prims;
    for (std::size_t i = 0; i < people.size(); ++i) {
      const Body body = walkingBody(people[i], pathState(people[i], tracks[i], t));
      scene.truth.poses.push_back({f, people[i].id, body.skeleton});
      for (Primitive& pr : bodyPrimitives(people[i], body, static_cast<int>(i))) prims.push_back(std::move(pr));
    }
    std::vector<cv::Mat> views;
    for (std::size_t c = 0; c < d.rig.cameras.size(); ++c) {
      const Camera& cam = d.rig.cameras[c];
      set.images[cam.id] = "images/" + cam.id + "/" + cv::format("%04d.jpg", f);
      cv::Mat image = backgrounds[c].clone();
      cv::Mat labels(cam.height, cam.width, CV_16U, cv::Scalar(0));
      // Painter's algorithm: farthest primitive first.
      std::vector<std::size_t> order(prims.size());
      for (std::size_t k = 0; k < prims.size(); ++k) {
        order[k] = k;
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (const auto& X : prims[k].points) centre += X;
        prims[k].depth = depthInCamera(cam, centre / double(prims[k].points.size()));
      }
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return prims[a].depth > prims[b].depth; });
      for (std::size_t k : order) drawPrimitive(cam, prims[k], image, labels, static_cast<int>(k) + 1);

      // Illumination and sensor noise.
      cv::Mat lit;
      image.convertTo(lit, CV_32FC3);
      cv::multiply(lit, lights[c], lit);
      cv::Mat n(lit.size(), CV_32FC3);
      noise.fill(n, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(3.0));
      lit += n;
      lit.convertTo(image, CV_8UC3);  // saturates
      views.push_back(image);

      // 2D ground truth with visibility from what the painter's algorithm left on top.
      for (std::size_t i = 0; i < people.size(); ++i) {
        const Skeleton3D& s3 = scene.truth.poses[scene.truth.poses.size() - people.size() + i].skeleton;
        PersonAnnotation ann;
        ann.frameset = f;
        ann.camera = cam.id;
        ann.person = people[i].id;
        bool any = false;
        for (int j = 0; j < kJointCount; ++j) {
          const auto px = projectPoint(cam, s3.joints[j]);
          if (!px) continue;
          JointAnnotation& ja = ann.joints[j];
          ja.x = px->x();
          ja.y = px->y();
          const int u = static_cast<int>(std::lround(px->x())), v = static_cast<int>(std::lround(px->y()));
          if (u < 0 || v < 0 || u >= cam.width || v >= cam.height) continue;  // outside: unlabelled
          const int label = labels.at<std::uint16_t>(v, u);
          bool visible = label == 0;  // only background there: the joint is on its own outline
          if (label > 0) {
            const Primitive& top = prims[static_cast<std::size_t>(label - 1)];
            visible = top.person == static_cast<int>(i) &&
                      std::find(top.joints.begin(), top.joints.end(), j) != top.joints.end();
          }
          ja.visibility = visible ? Visibility::Visible : Visibility::Occluded;
          any = true;
        }
        if (any) scene.annotations.items.push_back(std::move(ann));
      }
    }
    scene.images.push_back(std::move(views));
    d.framesets.push_back(std::move(set));
  }
  progress(static_cast<std::size_t>(options.framesets), static_cast<std::size_t>(options.framesets), "rendering");
  return scene;
}

Dataset writeDemoDataset(const fs::path& folder, const DemoOptions& options, const Progress& progress) {
  StagedFolder staged(folder);  // refuses a folder it must not replace before any work
  DemoScene scene = generateDemoScene(options, progress);
  const fs::path root = staged.path();
  const std::vector<int> jpeg = {cv::IMWRITE_JPEG_QUALITY, 93};
  for (std::size_t f = 0; f < scene.dataset.framesets.size(); ++f) {
    progress.throwIfCancelled();
    for (std::size_t c = 0; c < scene.dataset.cameras.size(); ++c) {
      const fs::path p = root / scene.dataset.framesets[f].images.at(scene.dataset.cameras[c]);
      fs::create_directories(p.parent_path());
      if (!cv::imwrite(p.string(), scene.images[f][c], jpeg)) throw Error(p.string(), "", "", "cannot write the image");
    }
  }
  saveDataset(scene.dataset, root);
  saveAnnotations(scene.annotations, root / kAnnotationsFileName);
  saveGroundTruth3D(scene.truth, root / kGroundTruthFileName);
  staged.commit();
  scene.dataset.folder = folder;
  return scene.dataset;
}

}  // namespace mvreid
