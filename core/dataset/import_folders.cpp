#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "dataset/import_common.hpp"
#include "dataset/importers.hpp"
#include "util/error.hpp"
#include "util/file_io.hpp"
#include "util/path_name.hpp"

namespace mvreid {
namespace fs = std::filesystem;

namespace {

// The last number in a file name: "cam1_000123.jpg" -> 123, "1699999999.125.png" -> 1699999999.125.
std::optional<double> lastNumber(const std::string& stem) {
  static const std::regex number(R"((\d+(?:\.\d+)?))");
  std::optional<std::string> last;
  for (auto it = std::sregex_iterator(stem.begin(), stem.end(), number); it != std::sregex_iterator(); ++it)
    last = (*it)[1].str();
  if (!last) return std::nullopt;
  const double value = std::strtod(last->c_str(), nullptr);  // 400 digits are +inf, not an exception
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

double modificationTime(const fs::path& p) {
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) throw Error(p.string(), "", "", "cannot read the file time");
  return static_cast<double>(st.st_mtim.tv_sec) + st.st_mtim.tv_nsec * 1e-9;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\""), b = s.find_last_not_of(" \t\r\"");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// camera,file,timestamp rows (a header line is allowed).
std::map<std::string, std::vector<std::pair<std::string, double>>> readTimestampCsv(const fs::path& csv) {
  std::istringstream in(readFileBytes(csv));
  std::map<std::string, std::vector<std::pair<std::string, double>>> out;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(trim(cell));
    const std::string item = "line " + std::to_string(lineNo);
    if (cells.size() != 3) throw Error(csv.string(), item, "", "expected camera,file,timestamp");
    char* end = nullptr;
    const double t = std::strtod(cells[2].c_str(), &end);
    if (cells[2].empty() || end != cells[2].c_str() + cells[2].size()) {
      if (lineNo == 1) continue;  // header
      throw Error(csv.string(), item, "timestamp", "not a number: \"" + cells[2] + "\"");
    }
    if (!std::isfinite(t)) throw Error(csv.string(), item, "timestamp", "not finite: \"" + cells[2] + "\"");
    // The image must lie inside its camera folder.
    checkRelativePath(cells[1], csv.string(), item, "file");
    out[cells[0]].push_back({cells[1], t});
  }
  return out;
}

}  // namespace

Dataset importFolders(const FolderImportOptions& options, const fs::path& output, const Progress& progress) {
  if (options.cameraFolders.empty()) throw Error("", "", "cameras", "no camera folders given");
  if (!options.cameraIds.empty() && options.cameraIds.size() != options.cameraFolders.size())
    throw Error("", "", "camera-ids", "need one id per camera folder");
  if (options.calibration.empty()) throw Error("", "", "calibration", "a calibration file is required");
  if (options.timestamps != "filename" && options.timestamps != "csv" && options.timestamps != "mtime")
    throw Error("", "", "timestamps", "expected filename, csv or mtime, got \"" + options.timestamps + "\"");
  if (!(options.timeScale > 0) || !std::isfinite(options.timeScale))
    throw Error("", "", "time-scale", "expected a positive number of seconds per unit");

  std::vector<std::string> ids;
  for (std::size_t i = 0; i < options.cameraFolders.size(); ++i) {
    fs::path folder = options.cameraFolders[i];
    if (folder.filename().empty()) folder = folder.parent_path();
    if (!options.cameraIds.empty()) {
      ids.push_back(options.cameraIds[i]);
      continue;
    }
    ids.push_back(folder.filename().string());
    detail::checkCameraIds({ids.back()}, options.cameraFolders[i].string(), "folder name");
  }
  detail::checkCameraIds(ids, "", options.cameraIds.empty() ? "folders" : "camera-ids");
  std::map<std::string, std::vector<std::pair<std::string, double>>> csv;
  if (options.timestamps == "csv") {
    if (options.timestampsCsv.empty()) throw Error("", "", "csv", "timestamps from a CSV need the CSV file");
    csv = readTimestampCsv(options.timestampsCsv);
  }

  std::error_code ec;
  std::vector<CameraStream> streams;
  std::map<std::string, fs::path> folderOf;
  for (std::size_t i = 0; i < options.cameraFolders.size(); ++i) {
    const fs::path& folder = options.cameraFolders[i];
    const std::string item = "camera \"" + ids[i] + "\"";
    if (!fs::is_directory(folder, ec))
      throw Error(folder.string(), item, "", fs::exists(folder, ec) ? "is not a folder" : "camera folder not found");
    folderOf[ids[i]] = folder;
    CameraStream s;
    s.camera = ids[i];
    if (options.timestamps == "csv") {
      auto it = csv.find(ids[i]);
      if (it == csv.end()) throw Error(options.timestampsCsv.string(), item, "", "no rows for this camera");
      std::set<std::string> names;
      for (const auto& [file, t] : it->second) {
        if (!fs::is_regular_file(folder / file, ec))
          throw Error(options.timestampsCsv.string(), item, file, "image not found in " + folder.string());
        if (!names.insert(fs::path(file).filename().string()).second)
          throw Error(options.timestampsCsv.string(), item, file, "a second image named " + fs::path(file).filename().string() +
                                                                      " for this camera");
        s.frames.push_back({t, file});
      }
    } else {
      std::vector<fs::path> files;
      for (const auto& e : detail::listFolder(folder, item))
        if (e.is_regular_file(ec) && detail::isImageFile(e.path())) files.push_back(e.path());
      for (const fs::path& f : files) {
        double t = 0;
        if (options.timestamps == "mtime") {
          t = modificationTime(f);
        } else {
          const auto n = lastNumber(f.stem().string());
          if (!n) throw Error(f.string(), item, "timestamp", "no number in the file name to take the time from");
          t = *n * options.timeScale;
        }
        s.frames.push_back({t, f.filename().string()});
      }
    }
    if (s.frames.empty()) throw Error(folder.string(), item, "", "no images (.jpg, .png, .bmp, .tif)");
    streams.push_back(std::move(s));
  }

  const Rig rig = detail::readRigForCameras(options.calibration, ids);
  SyncResult synced = synchroniseStreams(streams, options.sync);

  std::vector<fs::path> inputs = options.cameraFolders;
  inputs.push_back(options.calibration);
  if (!options.timestampsCsv.empty()) inputs.push_back(options.timestampsCsv);
  StagedFolder staged(output, inputs);
  Dataset d;
  d.name = options.name.empty() ? staged.target().filename().string() : options.name;
  d.source = "folders";
  d.cameras = ids;
  d.rig = rig;
  d.extra["import"] = {{"format", "folders"},
                       {"timestamps", options.timestamps},
                       {"tolerance", options.sync.tolerance},
                       {"rate", options.sync.targetRate},
                       {"reference frames", synced.referenceFrames},
                       {"dropped (spread)", synced.droppedSpread},
                       {"dropped (rate)", synced.droppedRate}};
  std::size_t done = 0;
  detail::ImageSources sources;
  for (FrameSet f : synced.framesets) {
    progress.throwIfCancelled();
    for (auto& [cam, name] : f.images) {
      const std::string rel = "images/" + cam + "/" + fs::path(name).filename().string();
      detail::placeImage(folderOf[cam] / name, staged.path(), rel, options.images);
      sources[rel] = (folderOf[cam] / name).string();
      name = rel;
    }
    d.framesets.push_back(std::move(f));
    progress(++done, synced.framesets.size(), "importing");
  }
  return detail::finishImport(std::move(d), staged, sources);
}

}  // namespace mvreid
