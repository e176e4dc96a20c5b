#pragma once
// The JSON point files of `mvreid project` and `mvreid triangulate`: 3D points, per-camera pixel
// tracks and their weights. Every value is checked (a number, finite, of a magnitude a camera can
// see) and every camera known, so no input becomes a silent default or a null result.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "geometry/camera.hpp"

namespace mvreid {

// Beyond these the arithmetic of projection and triangulation loses every digit.
inline constexpr double kMaxPointMetres = 1e6;
inline constexpr double kMaxPixelCoordinate = 1e6;

// {"points": [[X, Y, Z], ...]} in metres.
std::vector<Eigen::Vector3d> points3dFromJson(const nlohmann::json& json, const std::string& file);

// Pixel tracks: per camera of the rig the same number of points, each [x, y] or null.
struct PixelTracks {
  std::vector<std::string> cameras;                                   // in the file's order
  std::vector<std::vector<std::optional<Eigen::Vector2d>>> pixels;    // [camera][point]
  std::vector<std::vector<double>> weights;                           // [camera][point], empty if none
  std::size_t points() const { return pixels.empty() ? 0 : pixels.front().size(); }
};

// {"cameras": {"<id>": [[x, y] or null, ...], ...}}; every id a camera of `rig`.
PixelTracks points2dFromJson(const nlohmann::json& json, const std::string& file, const Rig& rig);

// {"cameras": {"<id>": [w or null, ...], ...}}: one non-negative finite weight per observed
// point of every camera of `tracks` (null where the point is null), no other camera.
void weightsFromJson(const nlohmann::json& json, const std::string& file, PixelTracks& tracks);

}  // namespace mvreid
