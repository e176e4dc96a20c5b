// The point files of `mvreid project` and `mvreid triangulate` (3D points, pixel tracks, their
// weights) on arbitrary bytes, over a two-camera rig: values or mvreid::Error.

#include <cstdint>
#include <string>

#include "geometry/point_files.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mvreid;
  static const Rig rig = [] {
    Rig r;
    for (const char* id : {"a", "b"}) {
      Camera c;
      c.id = id;
      c.width = 64;
      c.height = 48;
      r.cameras.push_back(c);
    }
    return r;
  }();
  Json json;
  try {
    json = parseJson(std::string(reinterpret_cast<const char*>(data), size), "points.json");
  } catch (const Error&) {
    return 0;
  }
  try {
    (void)points3dFromJson(json, "points3d.json");
  } catch (const Error&) {
  }
  try {
    PixelTracks tracks = points2dFromJson(json, "points2d.json", rig);
    weightsFromJson(json, "weights.json", tracks);
    for (const auto& w : tracks.weights)
      if (w.size() != tracks.points()) __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
