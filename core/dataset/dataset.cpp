#include "dataset/dataset.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <set>


#include "calibration/calibration_io.hpp"
#include "dataset/annotations.hpp"
#include "dataset/ground_truth.hpp"
#include "util/error.hpp"
#include "util/file_io.hpp"
#include "util/image_file.hpp"
#include "util/path_name.hpp"

namespace mvreid {
namespace fs = std::filesystem;

namespace {

std::string frameSetItem(int index) { return "frame-set " + std::to_string(index); }
std::string cameraItem(const std::string& id) { return "camera \"" + id + "\""; }

std::string formatSeconds(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", t);
  return buf;
}

}  // namespace

std::optional<cv::Size> readImageSize(const fs::path& path) {
  try {
    const ImageHeader h = readImageFileHeader(path);
    return cv::Size(h.width, h.height);
  } catch (const Error&) {
    return std::nullopt;
  }
}

fs::path Dataset::imagePath(const FrameSet& frameset, const std::string& camera) const {
  auto it = frameset.images.find(camera);
  if (it == frameset.images.end())
    throw Error((folder / kDatasetFileName).string(), frameSetItem(frameset.index), "images",
                "no image for camera \"" + camera + "\"");
  return folder / it->second;
}

const FrameSet* Dataset::findFrameSet(int index) const {
  for (const FrameSet& f : framesets)
    if (f.index == index) return &f;
  return nullptr;
}

std::optional<std::size_t> Dataset::frameSetPosition(int index) const {
  for (std::size_t i = 0; i < framesets.size(); ++i)
    if (framesets[i].index == index) return i;
  return std::nullopt;
}

std::optional<std::size_t> Dataset::cameraIndex(const std::string& camera) const {
  for (std::size_t i = 0; i < cameras.size(); ++i)
    if (cameras[i] == camera) return i;
  return std::nullopt;
}

const DatasetPerson* Dataset::findPerson(const std::string& id) const {
  for (const DatasetPerson& p : persons)
    if (p.id == id) return &p;
  return nullptr;
}

Json datasetToJson(const Dataset& d) {
  Json j = d.extra.is_object() ? d.extra : Json::object();
  j["schema"] = kDatasetSchema;
  j["version"] = kDatasetVersion;
  j["name"] = d.name;
  if (d.synthetic.empty()) {
    j["synthetic"] = false;
  } else {
    j["synthetic"] = d.synthetic;
  }
  if (!d.source.empty()) j["source"] = d.source;
  j["calibration"] = d.calibrationFile;
  j["cameras"] = d.cameras;
  Json persons = Json::array();
  for (const DatasetPerson& p : d.persons) {
    Json person = {{"id", p.id}, {"name", p.name}};
    if (!p.description.empty()) person["description"] = p.description;
    persons.push_back(person);
  }
  j["persons"] = persons;
  Json framesets = Json::array();
  for (const FrameSet& f : d.framesets) {
    Json images = Json::object();
    for (const auto& [cam, path] : f.images) images[cam] = path;
    framesets.push_back({{"index", f.index}, {"timestamp", f.timestamp}, {"images", images}});
  }
  j["framesets"] = framesets;
  return j;
}

Dataset datasetFromJson(const Json& j, const std::string& file) {
  const JsonReader r(file);
  if (!j.is_object()) r.fail("", "expected a JSON object");
  const std::string schema = r.string(j, "schema");
  if (schema != kDatasetSchema) r.fail("schema", "expected \"" + std::string(kDatasetSchema) + "\", got \"" + schema + "\"");
  const int version = r.integer(j, "version");
  if (version != kDatasetVersion)
    r.fail("version", "unsupported version " + std::to_string(version) + " (this build reads " +
                          std::to_string(kDatasetVersion) + ")");
  Dataset d;
  d.name = j.contains("name") ? r.string(j, "name") : std::string();
  d.calibrationFile = r.string(j, "calibration");
  if (d.calibrationFile.empty()) r.fail("calibration", "empty file name");
  if (fs::path(d.calibrationFile).is_absolute()) r.fail("calibration", "must be relative to the dataset folder");
  checkRelativePath(d.calibrationFile, file, "", "calibration");
  if (j.contains("synthetic")) {
    const Json& s = j["synthetic"];
    if (s.is_boolean()) {
      d.synthetic = s.get<bool>() ? kSyntheticDemoLabel : "";
    } else if (s.is_string()) {
      d.synthetic = s.get<std::string>();
    } else {
      r.fail("synthetic", "expected false or a label string");
    }
  }
  if (j.contains("source")) d.source = r.string(j, "source");

  const Json& cams = r.require(j, "cameras");
  if (!cams.is_array() || cams.empty()) r.fail("cameras", "expected a non-empty array of camera ids");
  std::set<std::string> camSet;
  for (const Json& c : cams) {
    if (!c.is_string() || c.get<std::string>().empty()) r.fail("cameras", "expected non-empty strings");
    const std::string id = c.get<std::string>();
    if (!camSet.insert(id).second) r.fail("cameras", "camera \"" + id + "\" listed twice");
    checkPathName(id, file, cameraItem(id), "cameras");
    d.cameras.push_back(id);
  }

  if (j.contains("persons")) {
    const Json& persons = j["persons"];
    if (!persons.is_array()) r.fail("persons", "expected an array");
    std::set<std::string> ids;
    for (std::size_t i = 0; i < persons.size(); ++i) {
      const JsonReader pr = r.withItem("person " + std::to_string(i));
      DatasetPerson p;
      p.id = pr.string(persons[i], "id");
      if (p.id.empty()) pr.fail("id", "empty");
      if (!ids.insert(p.id).second) pr.fail("id", "\"" + p.id + "\" listed twice");
      p.name = persons[i].contains("name") ? pr.string(persons[i], "name") : std::string();
      p.description = persons[i].contains("description") ? pr.string(persons[i], "description") : std::string();
      d.persons.push_back(std::move(p));
    }
  }

  const Json& sets = r.require(j, "framesets");
  if (!sets.is_array()) r.fail("framesets", "expected an array");
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const Json& s = sets[i];
    const JsonReader sr = r.withItem("framesets[" + std::to_string(i) + "]");
    FrameSet f;
    f.index = sr.integer(s, "index");
    const JsonReader fr = r.withItem(frameSetItem(f.index));
    f.timestamp = fr.number(s, "timestamp");
    const Json& images = fr.require(s, "images");
    if (!images.is_object()) fr.fail("images", "expected an object camera id -> image path");
    for (auto it = images.begin(); it != images.end(); ++it) {
      if (!it.value().is_string() || it.value().get<std::string>().empty())
        fr.fail("images." + it.key(), "expected a relative image path");
      if (!fs::path(it.value().get<std::string>()).is_absolute())
        checkRelativePath(it.value().get<std::string>(), file, frameSetItem(f.index), "images." + it.key());
      f.images[it.key()] = it.value().get<std::string>();
    }
    d.framesets.push_back(std::move(f));
  }

  static const std::set<std::string> known = {"schema", "version", "name", "synthetic", "source",
                                              "calibration", "cameras", "persons", "framesets"};
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!known.count(it.key())) d.extra[it.key()] = it.value();
  return d;
}

void validateDataset(const Dataset& d, const DatasetLoadOptions& options) {
  const std::string file = (d.folder / kDatasetFileName).string();
  const JsonReader r(file);
  if (d.cameras.empty()) r.fail("cameras", "no cameras");

  // Every camera must be calibrated.
  for (const std::string& cam : d.cameras) {
    if (!d.rig.indexOf(cam))
      throw Error(file, cameraItem(cam), "calibration",
                  "not in the calibration " + d.calibrationFile + " (it has: " + [&] {
                    std::string ids;
                    for (const std::string& id : d.rig.ids()) ids += (ids.empty() ? "" : ", ") + id;
                    return ids.empty() ? std::string("no cameras") : ids;
                  }() + ")");
  }

  std::set<int> indices;
  const FrameSet* previous = nullptr;
  for (const FrameSet& f : d.framesets) {
    const JsonReader fr = r.withItem(frameSetItem(f.index));
    if (!indices.insert(f.index).second) fr.fail("index", "used by more than one frame-set");
    if (!std::isfinite(f.timestamp)) fr.fail("timestamp", "not finite");
    if (previous && !(f.timestamp > previous->timestamp))
      fr.fail("timestamp", formatSeconds(f.timestamp) + " s is not after frame-set " + std::to_string(previous->index) +
                               " at " + formatSeconds(previous->timestamp) +
                               " s (timestamps must be sorted and unique)");
    previous = &f;
    for (const auto& [cam, path] : f.images) {
      if (!d.cameraIndex(cam)) fr.fail("images." + cam, "camera \"" + cam + "\" is not in the dataset's cameras");
      if (fs::path(path).is_absolute()) fr.fail("images." + cam, "path must be relative to the dataset folder");
    }
    for (const std::string& cam : d.cameras) {
      auto it = f.images.find(cam);
      if (it == f.images.end()) fr.fail("images", "no image for camera \"" + cam + "\"");
      if (!options.checkImages) continue;
      const fs::path p = d.folder / it->second;
      std::error_code ec;
      if (!fs::is_regular_file(p, ec)) fr.fail("images." + cam, "image not found: " + p.string());
      if (!options.checkImageSizes) continue;
      ImageHeader size;
      try {
        size = readImageFileHeader(p);
      } catch (const Error& e) {
        fr.fail("images." + cam, "not a readable image: " + p.string() + " (" + e.reason() + ")");
      }
      const Camera& c = d.rig.camera(cam);
      if (size.width != c.width || size.height != c.height)
        fr.fail("images." + cam, p.filename().string() + " is " + std::to_string(size.width) + "x" +
                                     std::to_string(size.height) + " but the calibration of camera \"" + cam +
                                     "\" is " + std::to_string(c.width) + "x" + std::to_string(c.height));
    }
  }
}

Dataset loadDataset(const fs::path& folder, const DatasetLoadOptions& options) {
  const fs::path file = folder / kDatasetFileName;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw Error(folder.string(), "", "", "not a dataset folder (does not exist)");
  if (!fs::exists(file, ec)) throw Error(folder.string(), "", "", "not a dataset folder (no dataset.json)");
  Dataset d = datasetFromJson(readJsonFile(file), file.string());
  d.folder = folder;
  const fs::path calibration = folder / d.calibrationFile;
  if (!fs::exists(calibration, ec))
    throw Error(file.string(), "", "calibration", "calibration file not found: " + calibration.string());
  Rig rig = readRig(calibration);
  d.rig = rig;
  validateDataset(d, options);
  d.rig = selectCameras(rig, d.cameras);
  // What a run must not overwrite: the dataset's own files, read now or later.
  noteInput(file);
  noteInput(calibration);
  noteInput(folder / kAnnotationsFileName);
  noteInput(folder / kGroundTruthFileName);
  for (const FrameSet& f : d.framesets)
    for (const auto& [cam, path] : f.images) noteInput(folder / path);
  return d;
}

void saveDataset(const Dataset& d, const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw Error(folder.string(), "", "", "cannot create folder: " + ec.message());
  const fs::path calibration = folder / d.calibrationFile;
  if (calibration.has_parent_path()) fs::create_directories(calibration.parent_path(), ec);
  writeRigJson(d.rig, calibration);
  writeJsonFileAtomic(folder / kDatasetFileName, datasetToJson(d));
}

cv::Mat loadDatasetImage(const Dataset& d, const FrameSet& frameset, const std::string& camera) {
  const fs::path p = d.imagePath(frameset, camera);
  try {
    return readColourImage(p);
  } catch (const Error& e) {
    throw Error(p.string(), frameSetItem(frameset.index) + ", " + cameraItem(camera), "", e.reason());
  }
}

std::vector<int> frameSetIndices(const Dataset& dataset) {
  std::vector<int> indices;
  indices.reserve(dataset.framesets.size());
  for (const FrameSet& f : dataset.framesets) indices.push_back(f.index);
  return indices;
}

}  // namespace mvreid
