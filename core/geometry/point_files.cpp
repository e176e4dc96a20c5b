#include "geometry/point_files.hpp"

#include <cmath>
#include <cstdio>

#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid {

namespace {

std::string indexed(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// A coordinate: a number, finite and within `limit`.
double coordinate(const JsonReader& r, const nlohmann::json& v, const std::string& field, double limit,
                  const char* unit) {
  if (!v.is_number()) r.fail(field, "expected numbers");
  const double x = v.get<double>();
  if (!std::isfinite(x)) r.fail(field, "not finite");
  if (std::abs(x) > limit) r.fail(field, shortNumber(x) + " is beyond " + shortNumber(limit) + " " + unit);
  return x;
}

}  // namespace

std::vector<Eigen::Vector3d> points3dFromJson(const nlohmann::json& json, const std::string& file) {
  const JsonReader r(file);
  const nlohmann::json& pts = r.require(json, "points");
  if (!pts.is_array()) r.fail("points", "expected an array of [X, Y, Z]");
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const nlohmann::json& p = pts[i];
    const std::string field = indexed("points", i);
    if (!p.is_array() || p.size() != 3) r.fail(field, "expected [X, Y, Z] in metres");
    Eigen::Vector3d X;
    for (int d = 0; d < 3; ++d) X[d] = coordinate(r, p[d], field, kMaxPointMetres, "m");
    out.push_back(X);
  }
  return out;
}

PixelTracks points2dFromJson(const nlohmann::json& json, const std::string& file, const Rig& rig) {
  const JsonReader r(file);
  const nlohmann::json& cams = r.require(json, "cameras");
  if (!cams.is_object()) r.fail("cameras", "expected an object of camera id -> [[x, y] or null, ...]");
  if (cams.empty()) r.fail("cameras", "no camera");
  PixelTracks out;
  for (const auto& [id, list] : cams.items()) {
    const std::string field = "cameras." + id;
    if (!rig.indexOf(id)) r.fail(field, "camera not in the calibration");
    if (!list.is_array()) r.fail(field, "expected an array of [x, y] or null");
    if (!out.pixels.empty() && list.size() != out.points())
      r.fail(field, "has " + std::to_string(list.size()) + " points, camera \"" + out.cameras.front() + "\" " +
                        std::to_string(out.points()));
    std::vector<std::optional<Eigen::Vector2d>> pixels;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const nlohmann::json& p = list[i];
      if (p.is_null()) {
        pixels.emplace_back();
        continue;
      }
      const std::string at = indexed(field, i);
      if (!p.is_array() || p.size() != 2) r.fail(at, "expected [x, y] or null");
      pixels.emplace_back(Eigen::Vector2d(coordinate(r, p[0], at, kMaxPixelCoordinate, "pixels"),
                                          coordinate(r, p[1], at, kMaxPixelCoordinate, "pixels")));
    }
    out.cameras.push_back(id);
    out.pixels.push_back(std::move(pixels));
  }
  return out;
}

void weightsFromJson(const nlohmann::json& json, const std::string& file, PixelTracks& tracks) {
  const JsonReader r(file);
  const nlohmann::json& cams = r.require(json, "cameras");
  if (!cams.is_object()) r.fail("cameras", "expected an object of camera id -> [weight or null, ...]");
  for (const auto& [id, list] : cams.items()) {
    bool known = false;
    for (const std::string& c : tracks.cameras) known = known || c == id;
    if (!known) r.fail("cameras." + id, "camera not in the points file");
  }
  tracks.weights.assign(tracks.cameras.size(), {});
  for (std::size_t c = 0; c < tracks.cameras.size(); ++c) {
    const std::string field = "cameras." + tracks.cameras[c];
    if (!cams.contains(tracks.cameras[c])) r.fail(field, "missing: every camera of the points file needs its weights");
    const nlohmann::json& list = cams[tracks.cameras[c]];
    if (!list.is_array()) r.fail(field, "expected an array of weights");
    if (list.size() != tracks.points())
      r.fail(field, "has " + std::to_string(list.size()) + " weights for " + std::to_string(tracks.points()) + " points");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string at = indexed(field, i);
      const nlohmann::json& w = list[i];
      if (!tracks.pixels[c][i]) {
        if (!w.is_null() && !w.is_number()) r.fail(at, "expected a weight or null");
        tracks.weights[c].push_back(0.0);
        continue;
      }
      if (!w.is_number()) r.fail(at, w.is_null() ? "no weight for an observed point" : "expected a number");
      const double value = w.get<double>();
      if (!std::isfinite(value) || value < 0) r.fail(at, "expected a finite weight >= 0, got " + shortNumber(value));
      tracks.weights[c].push_back(value);
    }
  }
}

}  // namespace mvreid
