// aniposelib's TOML calibration, shared by anipose, Pose2Sim, FreeMoCap and Caliscope: one table
// per camera ([cam_0], [cam_1], ... or named after the camera) with name, size = [width, height],
// matrix (K), distortions (OpenCV order), rotation (Rodrigues vector) and translation
// (world-to-camera), fisheye; a [metadata] table beside them. The translation unit is the
// calibrating tool's: Pose2Sim and Caliscope write metres, anipose the board's unit (usually
// millimetres), and the file does not say.

#include <algorithm>
#include <cmath>
#include <sstream>

#include <toml++/toml.h>

#include "calibration/calibration_io.hpp"
#include "geometry/rotation.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"
#include "util/nesting.hpp"

namespace mvreid {
namespace fs = std::filesystem;
namespace {

std::vector<double> numbers(const toml::node* node, const std::string& file, const std::string& item,
                            const std::string& field, std::size_t count) {
  if (!node) throw Error(file, item, field, "missing");
  const toml::array* a = node->as_array();
  if (!a) throw Error(file, item, field, "expected an array of numbers");
  std::vector<double> out;
  for (const auto& v : *a) {
    const auto d = v.value<double>();
    if (!d || !std::isfinite(*d)) throw Error(file, item, field, "expected finite numbers");
    out.push_back(*d);
  }
  if (count && out.size() != count)
    throw Error(file, item, field, "expected " + std::to_string(count) + " numbers but got " + std::to_string(out.size()));
  return out;
}

Eigen::Matrix3d matrix3(const toml::node* node, const std::string& file, const std::string& item) {
  if (!node) throw Error(file, item, "matrix", "missing");
  const toml::array* rows = node->as_array();
  if (!rows || rows->size() != 3) throw Error(file, item, "matrix", "expected 3 rows of 3 numbers");
  Eigen::Matrix3d K;
  for (int r = 0; r < 3; ++r) {
    const auto row = numbers(rows->get(static_cast<std::size_t>(r)), file, item, "matrix", 3);
    for (int c = 0; c < 3; ++c) K(r, c) = row[static_cast<std::size_t>(c)];
  }
  return K;
}

toml::array array(const std::vector<double>& v) {
  toml::array a;
  for (double x : v) a.push_back(x);
  return a;
}

}  // namespace

Rig readRigToml(const fs::path& path, double metresPerUnit) {
  const std::string file = path.string();
  if (!(metresPerUnit > 0) || !std::isfinite(metresPerUnit)) throw Error(file, "", "unit", "expected a positive unit");
  const std::string bytes = readFileBytes(path);
  checkTomlText(bytes, file);
  toml::table root;
  try {
    root = toml::parse(bytes, file);
  } catch (const toml::parse_error& e) {
    throw Error(file, "", "",
                "not valid TOML at line " + std::to_string(e.source().begin.line) + ", column " +
                    std::to_string(e.source().begin.column) + ": " + std::string(e.description()));
  }
  // Cameras in file order (the library keeps tables sorted by key: cam_10 before cam_2).
  std::vector<std::pair<std::string, const toml::table*>> tables;
  for (const auto& [key, node] : root) {
    const toml::table* t = node.as_table();
    if (!t || key.str() == "metadata") continue;
    tables.emplace_back(std::string(key.str()), t);
  }
  std::stable_sort(tables.begin(), tables.end(), [](const auto& a, const auto& b) {
    return a.second->source().begin.line < b.second->source().begin.line;
  });
  Rig rig;
  for (const auto& [key, t] : tables) {
    Camera cam;
    cam.id = t->get("name") ? t->get("name")->value<std::string>().value_or("") : key;
    if (cam.id.empty()) throw Error(file, "table [" + key + "]", "name", "expected a string");
    const std::string item = "camera \"" + cam.id + "\"";
    if (t->get("size")) {
      const auto size = numbers(t->get("size"), file, item, "size", 2);
      if (size[0] != std::floor(size[0]) || size[1] != std::floor(size[1]) || size[0] < 0 || size[1] < 0 ||
          size[0] > 1e6 || size[1] > 1e6)
        throw Error(file, item, "size", "expected [width, height] in whole pixels");
      cam.width = static_cast<int>(size[0]);
      cam.height = static_cast<int>(size[1]);
    }
    cam.K = matrix3(t->get("matrix"), file, item);
    cam.distortion = numbers(t->get("distortions"), file, item, "distortions", 0);
    const auto r = numbers(t->get("rotation"), file, item, "rotation", 3);
    const auto tr = numbers(t->get("translation"), file, item, "translation", 3);
    cam.R = rotationFromRodrigues({r[0], r[1], r[2]});
    cam.t = Eigen::Vector3d(tr[0], tr[1], tr[2]) * metresPerUnit;
    if (const toml::node* f = t->get("fisheye")) {
      const auto fisheye = f->value<bool>();
      if (!fisheye) throw Error(file, item, "fisheye", "expected true or false");
      const bool distorted = std::any_of(cam.distortion.begin(), cam.distortion.end(), [](double d) { return d != 0; });
      if (*fisheye && distorted)
        throw Error(file, item, "fisheye", "the fisheye lens model is not supported (OpenCV's standard model only)");
    }
    rig.cameras.push_back(std::move(cam));
  }
  if (rig.cameras.empty()) throw Error(file, "", "", "no camera tables (expected [cam_0] with matrix, rotation, ...)");
  rig.source = {"toml", "world-to-camera, rotation as a Rodrigues vector (aniposelib)", lengthUnitName(metresPerUnit), file};
  rig.world = WorldFrame::Source;
  try {
    validateRig(rig, file);
  } catch (const Error& e) {
    if (metresPerUnit == 1.0 && e.field() == "t")
      throw Error(file, e.item(), e.field(), e.reason() + " (anipose writes the board's unit: give the unit, e.g. mm)");
    throw;
  }
  return rig;
}

std::string rigTomlText(const Rig& rig, const std::string& file, double metresPerUnit) {
  if (!(metresPerUnit > 0) || !std::isfinite(metresPerUnit)) throw Error(file, "", "unit", "expected a positive unit");
  std::ostringstream out;
  // One table at a time, so the cameras keep their order in the file.
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const Camera& c = rig.cameras[i];
    toml::array K;
    for (int r = 0; r < 3; ++r) K.push_back(array({c.K(r, 0), c.K(r, 1), c.K(r, 2)}));
    const Eigen::Vector3d rv = rodriguesFromRotation(c.R);
    const Eigen::Vector3d t = c.t / metresPerUnit;
    toml::table cam{{"name", c.id},
                    {"size", array({static_cast<double>(c.width), static_cast<double>(c.height)})},
                    {"matrix", K},
                    {"distortions", array(c.distortion.empty() ? std::vector<double>(4, 0.0) : c.distortion)},
                    {"rotation", array({rv.x(), rv.y(), rv.z()})},
                    {"translation", array({t.x(), t.y(), t.z()})},
                    {"fisheye", false}};
    out << toml::table{{"cam_" + std::to_string(i), cam}} << "\n\n";
  }
  out << toml::table{{"metadata", toml::table{{"adjusted", false}, {"error", 0.0}}}} << "\n";
  return out.str();
}

void writeRigToml(const Rig& rig, const fs::path& path, double metresPerUnit) {
  writeFileAtomic(path, rigTomlText(rig, path.string(), metresPerUnit));
}

}  // namespace mvreid
