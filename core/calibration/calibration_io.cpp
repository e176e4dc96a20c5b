#include "calibration/calibration_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

#include "calibration/xml_scanner.hpp"
#include "geometry/rotation.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"
#include "util/limits.hpp"
#include "util/path_name.hpp"

namespace mvreid {
namespace fs = std::filesystem;

namespace {

std::string cameraItem(const std::string& id) { return "camera \"" + id + "\""; }

Eigen::Matrix3d toMatrix3(const std::vector<double>& v) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = v[r * 3 + c];
  return M;
}

Json matrixJson(const Eigen::Matrix3d& M) {
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({M(r, 0), M(r, 1), M(r, 2)});
  return rows;
}

// An image side read as a number: whole, in 0..kMaxImageSide (converting 1e12 to int would be
// undefined, and a side beyond the image limit is no camera this program can use).
int imageSide(double v, const std::string& file, const std::string& item, const std::string& field) {
  if (!(v >= 0 && v <= kMaxImageSide && v == std::floor(v))) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    throw Error(file, item, field, std::string(text) + " is not a whole number of pixels from 0 to " + std::to_string(kMaxImageSide));
  }
  return static_cast<int>(v);
}

std::string lowerExtension(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Rigs carry the file they came from, so later errors can name it.
Rig finish(Rig rig, const fs::path& path, const std::string& format, const std::string& convention,
           const std::string& units) {
  rig.source.format = format;
  rig.source.convention = convention;
  rig.source.units = units;
  rig.source.file = path.string();
  rig.world = WorldFrame::Source;
  validateRig(rig, path.string());
  return rig;
}

}  // namespace

CalibrationFormat calibrationFormatFromName(const std::string& name) {
  static const std::pair<const char*, CalibrationFormat> names[] = {
      {"auto", CalibrationFormat::Auto},         {"opencv", CalibrationFormat::OpenCv},
      {"openptrack", CalibrationFormat::OpenPTrack}, {"panoptic", CalibrationFormat::Panoptic},
      {"campus", CalibrationFormat::Campus},     {"shelf", CalibrationFormat::Campus},
      {"qualisys", CalibrationFormat::Qualisys}, {"json", CalibrationFormat::Json},
      {"toml", CalibrationFormat::Toml},         {"easymocap", CalibrationFormat::EasyMocap},
      {"jarvis", CalibrationFormat::Jarvis}};
  for (const auto& [n, f] : names)
    if (name == n) return f;
  throw Error("", "", "format", "unknown calibration format \"" + name +
                                    "\" (expected auto, opencv, openptrack, panoptic, campus, qualisys, json, toml, easymocap or jarvis)");
}

std::string calibrationFormatName(CalibrationFormat format) {
  switch (format) {
    case CalibrationFormat::Auto: return "auto";
    case CalibrationFormat::OpenCv: return "opencv";
    case CalibrationFormat::OpenPTrack: return "openptrack";
    case CalibrationFormat::Panoptic: return "panoptic";
    case CalibrationFormat::Campus: return "campus";
    case CalibrationFormat::Qualisys: return "qualisys";
    case CalibrationFormat::Json: return "json";
    case CalibrationFormat::Toml: return "toml";
    case CalibrationFormat::EasyMocap: return "easymocap";
    case CalibrationFormat::Jarvis: return "jarvis";
  }
  return "unknown";
}

double lengthUnitFromName(const std::string& name, const std::string& field) {
  if (name == "m") return 1.0;
  if (name == "cm") return 0.01;
  if (name == "mm") return 0.001;
  throw Error("", "", field, "expected m, cm or mm but got \"" + name + "\"");
}

std::string lengthUnitName(double metresPerUnit) {
  if (metresPerUnit == 1.0) return "metres";
  if (metresPerUnit == 0.01) return "centimetres";
  if (metresPerUnit == 0.001) return "millimetres";
  return std::to_string(metresPerUnit) + " m per unit";
}

CalibrationFormat detectCalibrationFormat(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    return fs::exists(path / "intri.yml", ec) ? CalibrationFormat::EasyMocap : CalibrationFormat::Jarvis;
  const std::string ext = lowerExtension(path);
  if (ext == ".toml") return CalibrationFormat::Toml;
  if (path.filename() == "intri.yml" || path.filename() == "extri.yml") return CalibrationFormat::EasyMocap;
  const std::string bytes = readFileBytes(path);
  if (bytes.find_first_not_of(" \t\r\n") == std::string::npos) throw Error(path.string(), "", "", "is empty");
  const std::string head = bytes.substr(0, 4096);
  if (head.find("<calibration") != std::string::npos && head.find("<cameras") != std::string::npos)
    return CalibrationFormat::Qualisys;
  if (ext == ".yaml" || ext == ".yml" || head.rfind("%YAML", 0) == 0) {
    if (bytes.find("inverse_poses") != std::string::npos || bytes.find("poses:") != std::string::npos)
      return CalibrationFormat::OpenPTrack;
    return CalibrationFormat::OpenCv;
  }
  const auto first = head.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && head[first] == '{') {
    const Json j = parseJson(bytes, path.string());
    if (j.contains("schema") && j["schema"] == "mvreid.calibration") return CalibrationFormat::Json;
    if (j.contains("cameras") && j.contains("calibDataSource")) return CalibrationFormat::Panoptic;
    if (j.contains("cameras") && j["cameras"].is_array()) {
      const Json& cams = j["cameras"];
      if (!cams.empty() && cams.front().is_object() && cams.front().contains("distCoef")) return CalibrationFormat::Panoptic;
    }
    bool campus = !j.empty();
    for (const auto& [key, value] : j.items()) campus = campus && value.is_object() && value.contains("fx") && value.contains("T");
    if (campus) return CalibrationFormat::Campus;
  }
  throw Error(path.string(), "", "", "unknown calibration format (give the format)");
}

Rig readRig(const fs::path& path, const CalibrationReadOptions& options) {
  CalibrationFormat format = options.format;
  if (format == CalibrationFormat::Auto) format = detectCalibrationFormat(path);
  const double unit = options.metresPerUnit;
  if (unit != 0 && format != CalibrationFormat::Toml && format != CalibrationFormat::EasyMocap &&
      format != CalibrationFormat::Jarvis)
    throw Error(path.string(), "", "unit",
                "applies to toml, easymocap and jarvis only (" + calibrationFormatName(format) + " files give their unit)");
  if (!(unit >= 0) || !std::isfinite(unit)) throw Error(path.string(), "", "unit", "expected a positive unit");
  Rig rig;
  switch (format) {
    case CalibrationFormat::Json: rig = readRigJson(path); break;
    case CalibrationFormat::OpenCv: rig = readRigOpenCv(path); break;
    case CalibrationFormat::OpenPTrack: rig = readRigOpenPTrack(path); break;
    case CalibrationFormat::Panoptic: rig = readRigPanoptic(path); break;
    case CalibrationFormat::Campus: rig = readRigCampus(path); break;
    case CalibrationFormat::Qualisys: rig = readRigQualisys(path); break;
    case CalibrationFormat::Toml: rig = readRigToml(path, unit > 0 ? unit : 1.0); break;
    case CalibrationFormat::EasyMocap: rig = readRigEasyMocap(path, unit > 0 ? unit : 1.0); break;
    case CalibrationFormat::Jarvis: rig = readRigJarvis(path, unit > 0 ? unit : 0.001); break;
    case CalibrationFormat::Auto: break;
  }
  if (!options.cameras.empty()) {
    std::set<std::string> chosen;
    for (const auto& id : options.cameras) {
      if (!chosen.insert(id).second) throw Error(path.string(), cameraItem(id), "cameras", "chosen twice");
      if (!rig.indexOf(id)) {
        std::string known;
        for (const auto& c : rig.cameras) known += (known.empty() ? "" : ", ") + c.id;
        throw Error(path.string(), cameraItem(id), "", "not in the calibration (it has " + known + ")");
      }
    }
    rig = selectCameras(rig, options.cameras);
  }
  if (options.world == WorldFrame::FirstCamera && !rig.cameras.empty()) rig = toCameraWorld(rig, 0);
  return rig;
}

void validateRig(const Rig& rig, const std::string& file, double maxDistanceMetres) {
  if (rig.cameras.empty()) throw Error(file, "", "cameras", "no camera in the calibration");
  std::set<std::string> ids;
  for (const auto& c : rig.cameras) {
    const std::string item = cameraItem(c.id);
    if (c.id.empty()) throw Error(file, "camera with empty name", "id", "must not be empty");
    if (!ids.insert(c.id).second) throw Error(file, item, "id", "appears twice");
    // Camera ids name the image folders of datasets.
    checkPathName(c.id, file, item, "id");
    if (c.width < 0 || c.height < 0) throw Error(file, item, "image size", "must not be negative");
    // 0x0 is "unknown" (formats that carry no size); one side alone is not an image.
    if ((c.width == 0) != (c.height == 0))
      throw Error(file, item, "image size", std::to_string(c.width) + "x" + std::to_string(c.height) +
                                                ": a camera of 0 pixels on one side (give both sides, or neither)");
    if (c.width > kMaxImageSide || c.height > kMaxImageSide)
      throw Error(file, item, "image size", std::to_string(c.width) + "x" + std::to_string(c.height) + " is beyond " +
                                                std::to_string(kMaxImageSide) + " pixels a side");
    if (!c.K.allFinite()) throw Error(file, item, "K", "holds a value that is not finite");
    if (!(c.K(0, 0) > 0) || !(c.K(1, 1) > 0))
      throw Error(file, item, "K", "focal lengths must be positive (fx = " + std::to_string(c.K(0, 0)) +
                                       ", fy = " + std::to_string(c.K(1, 1)) + ")");
    if (c.K(1, 0) != 0 || c.K(2, 0) != 0 || c.K(2, 1) != 0 || c.K(2, 2) != 1)
      throw Error(file, item, "K", "expected an upper-triangular camera matrix with K(2,2) = 1");
    for (double d : c.distortion)
      if (!std::isfinite(d)) throw Error(file, item, "distortion", "holds a value that is not finite");
    // OpenCV's models only: a count in between has no defined meaning.
    const std::size_t n = c.distortion.size();
    if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14)
      throw Error(file, item, "distortion",
                  "expected 4, 5, 8, 12 or 14 coefficients (OpenCV's models) but got " + std::to_string(n));
    checkRotation(c.R, file, item, "R");
    if (!c.t.allFinite()) throw Error(file, item, "t", "holds a value that is not finite");
    const double distance = c.centre().stableNorm();  // no overflow to inf for 1e300 m
    if (distance > maxDistanceMetres)
    {
      char metres[32];
      // Whole metres; 1e300 m printed as such, never wrapped around through an integer.
      std::snprintf(metres, sizeof metres, distance < 1e15 ? "%.0f" : "%.3g", distance);
      throw Error(file, item, "t", std::string("puts the camera ") + metres + " m from the origin: wrong units?");
    }
  }
}

// ---------------------------------------------------------------- own JSON

Rig readRigJson(const fs::path& path) {
  const Json j = readJsonFile(path);
  JsonReader r(path.string());
  if (r.string(j, "schema") != "mvreid.calibration") r.fail("schema", "expected \"mvreid.calibration\"");
  if (r.integer(j, "version") != 1) r.fail("version", "unsupported version (this program reads version 1)");
  Rig rig;
  const Json& cams = r.require(j, "cameras");
  if (!cams.is_array()) r.fail("cameras", "expected an array");
  for (std::size_t i = 0; i < cams.size(); ++i) {
    const Json& c = cams[i];
    JsonReader cr = r.withItem("camera " + std::to_string(i));
    Camera cam;
    cam.id = cr.string(c, "id");
    cr = r.withItem(cameraItem(cam.id));
    cam.width = cr.integer(c, "width");
    cam.height = cr.integer(c, "height");
    cam.K = toMatrix3(cr.matrix(c, "K", 3, 3));
    if (c.contains("distortion")) cam.distortion = cr.vector(c, "distortion");
    cam.R = toMatrix3(cr.matrix(c, "R", 3, 3));
    const auto t = cr.matrix(c, "t", 3, 1);
    cam.t = Eigen::Vector3d(t[0], t[1], t[2]);
    rig.cameras.push_back(cam);
  }
  const std::string world = r.string(j, "world", "source");
  if (world != "source" && world != "first-camera") r.fail("world", "expected \"source\" or \"first-camera\"");
  const Json source = j.contains("source") && !j["source"].is_null() ? j["source"] : Json::object();
  if (!source.is_object()) r.fail("source", "expected an object");
  const JsonReader sr = r.withItem("source");
  rig.source.format = sr.string(source, "format", "json");
  rig.source.convention = sr.string(source, "convention", "world-to-camera R, t");
  rig.source.units = sr.string(source, "units", "metres");
  rig.source.file = path.string();
  validateRig(rig, path.string());
  rig.world = world == "first-camera" ? WorldFrame::FirstCamera : WorldFrame::Source;
  return rig;
}

Json rigToJson(const Rig& rig) {
  Json j;
  j["schema"] = "mvreid.calibration";
  j["version"] = 1;
  j["world"] = rig.world == WorldFrame::FirstCamera ? "first-camera" : "source";
  j["source"] = {{"format", rig.source.format}, {"convention", rig.source.convention},
                 {"units", rig.source.units}, {"file", rig.source.file}};
  j["cameras"] = Json::array();
  for (const auto& c : rig.cameras) {
    j["cameras"].push_back({{"id", c.id},
                            {"width", c.width},
                            {"height", c.height},
                            {"K", matrixJson(c.K)},
                            {"distortion", c.distortion},
                            {"R", matrixJson(c.R)},
                            {"t", {c.t.x(), c.t.y(), c.t.z()}}});
  }
  return j;
}

void writeRigJson(const Rig& rig, const fs::path& path) {
  // Never write what the readers would refuse.
  validateRig(rig, path.string());
  // max_digits10 through nlohmann's default double formatting keeps the round trip exact.
  writeJsonFileAtomic(path, rigToJson(rig));
}

// ---------------------------------------------------------------- CMU Panoptic

Rig readRigPanoptic(const fs::path& path) {
  const Json j = readJsonFile(path);
  JsonReader r(path.string());
  const Json& cams = r.require(j, "cameras");
  if (!cams.is_array()) r.fail("cameras", "expected an array");
  Rig rig;
  for (std::size_t i = 0; i < cams.size(); ++i) {
    const Json& c = cams[i];
    JsonReader cr = r.withItem("camera " + std::to_string(i));
    Camera cam;
    cam.id = cr.string(c, "name");
    cr = r.withItem(cameraItem(cam.id));
    const auto res = cr.matrix(c, "resolution", 1, 2);
    cam.width = imageSide(res[0], path.string(), cameraItem(cam.id), "resolution");
    cam.height = imageSide(res[1], path.string(), cameraItem(cam.id), "resolution");
    cam.K = toMatrix3(cr.matrix(c, "K", 3, 3));
    cam.distortion = cr.vector(c, "distCoef");
    cam.R = toMatrix3(cr.matrix(c, "R", 3, 3));
    const auto t = cr.matrix(c, "t", 3, 1);
    cam.t = Eigen::Vector3d(t[0], t[1], t[2]) / 100.0;  // centimetres
    rig.cameras.push_back(cam);
  }
  return finish(rig, path, "panoptic", "world-to-camera R, t (x_cam = R X + t)", "centimetres");
}

// ---------------------------------------------------------------- Campus / Shelf

Rig readRigCampus(const fs::path& path) {
  const Json j = readJsonFile(path);
  JsonReader r(path.string());
  if (!j.is_object() || j.empty()) r.fail("", "expected an object of cameras keyed by name");
  Rig rig;
  for (const auto& [id, c] : j.items()) {
    JsonReader cr = r.withItem(cameraItem(id));
    if (!c.is_object()) cr.fail("", "expected an object");
    Camera cam;
    cam.id = id;
    // The file carries no image size; an optional width/height is honoured, else unknown (0).
    cam.width = c.contains("width") ? cr.integer(c, "width") : 0;
    cam.height = c.contains("height") ? cr.integer(c, "height") : 0;
    cam.K = Eigen::Matrix3d::Identity();
    cam.K(0, 0) = cr.number(c, "fx");
    cam.K(1, 1) = cr.number(c, "fy");
    cam.K(0, 2) = cr.number(c, "cx");
    cam.K(1, 2) = cr.number(c, "cy");
    const auto k = cr.vector(c, "k");
    const auto p = cr.vector(c, "p");
    if (k.size() != 3) cr.fail("k", "expected 3 radial coefficients, got " + std::to_string(k.size()));
    if (p.size() != 2) cr.fail("p", "expected 2 tangential coefficients, got " + std::to_string(p.size()));
    cam.distortion = {k[0], k[1], p[0], p[1], k[2]};
    cam.R = toMatrix3(cr.matrix(c, "R", 3, 3));
    const auto T = cr.matrix(c, "T", 3, 1);
    // Checked against the dataset's ground truth: x_cam = R (X - T), T the camera centre in millimetres.
    const Eigen::Vector3d centre = Eigen::Vector3d(T[0], T[1], T[2]) / 1000.0;
    if (!centre.allFinite()) cr.fail("T", "holds a value that is not finite");
    checkRotation(cam.R, path.string(), cameraItem(id), "R");
    cam.t = -cam.R * centre;
    rig.cameras.push_back(cam);
  }
  return finish(rig, path, "campus", "x_cam = R (X - T), T the camera centre", "millimetres");
}

// ---------------------------------------------------------------- Qualisys

Rig readRigQualisys(const fs::path& path) {
  const std::string text = readFileBytes(path);
  const std::vector<XmlElement> elements = scanXmlElements(text, path.string());
  Rig rig;
  const XmlElement* camera = nullptr;
  Camera cam;
  bool haveTransform = false, haveIntrinsic = false;
  auto flush = [&]() {
    if (!camera) return;
    const std::string item = cameraItem(cam.id);
    if (!haveTransform) throw Error(path.string(), item, "transform", "missing");
    if (!haveIntrinsic) throw Error(path.string(), item, "intrinsic", "missing");
    rig.cameras.push_back(cam);
    camera = nullptr;
  };
  for (const auto& e : elements) {
    if (e.closing) {
      if (e.name == "camera") flush();
      continue;
    }
    if (e.name == "camera") {
      flush();
      camera = &e;
      cam = Camera{};
      haveTransform = haveIntrinsic = false;
      cam.id = e.attribute("serial");
      if (cam.id.empty()) throw Error(path.string(), "camera", "serial", "missing");
      if (e.selfClosing) throw Error(path.string(), cameraItem(cam.id), "", "camera without transform and intrinsic");
      continue;
    }
    if (!camera) continue;
    const std::string item = cameraItem(cam.id);
    auto num = [&](const XmlElement& el, const char* name) { return el.number(name, path.string(), item); };
    if (e.name == "fov_video") {
      cam.width = imageSide(num(e, "right") - num(e, "left") + 1, path.string(), item, "fov_video");
      cam.height = imageSide(num(e, "bottom") - num(e, "top") + 1, path.string(), item, "fov_video");
    } else if (e.name == "transform") {
      Eigen::Matrix3d M;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) M(r, c) = num(e, ("r" + std::to_string(r + 1) + std::to_string(c + 1)).c_str());
      const Eigen::Vector3d centre(num(e, "x") / 1000.0, num(e, "y") / 1000.0, num(e, "z") / 1000.0);
      checkRotation(M, path.string(), item, "transform");
      // The rows of M are the camera axes in the world with the camera looking along -z
      // (checked: the optical axes -M.row(2) of all cameras meet in the capture volume);
      // flipping y and z gives OpenCV's camera frame (x right, y down, z forward).
      cam.R = Eigen::Vector3d(1, -1, -1).asDiagonal() * M;
      cam.t = -cam.R * centre;
      haveTransform = true;
    } else if (e.name == "intrinsic") {
      // Qualisys stores focal lengths and principal point in 1/64 pixel units.
      cam.K = Eigen::Matrix3d::Identity();
      cam.K(0, 0) = num(e, "focalLengthU") / 64.0;
      cam.K(1, 1) = num(e, "focalLengthV") / 64.0;
      cam.K(0, 2) = num(e, "centerPointU") / 64.0;
      cam.K(1, 2) = num(e, "centerPointV") / 64.0;
      cam.distortion = {num(e, "radialDistortion1"), num(e, "radialDistortion2"), num(e, "tangentalDistortion1"),
                        num(e, "tangentalDistortion2"), num(e, "radialDistortion3")};
      haveIntrinsic = true;
    }
  }
  flush();
  return finish(rig, path, "qualisys", "camera pose in world (rows of R are camera axes, camera looks along -z)",
                "millimetres; intrinsics in 1/64 pixel");
}

}  // namespace mvreid
