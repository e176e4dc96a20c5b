#include "synthetic/demo_room.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "geometry/projection.hpp"
#include "synthetic/raster.hpp"

namespace mvreid::synthetic {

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
    fillPolygon(image, pts, shadedColour(q.colour, 1.0), cv::LINE_AA);
  }
  return image;
}

}  // namespace mvreid::synthetic
