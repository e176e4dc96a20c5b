#include <algorithm>
#include <cmath>
#include <optional>
#include <regex>

#include "dataset/import_common.hpp"
#include "dataset/importers.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace fs = std::filesystem;

namespace {

// "<cam>_<digits>.jpg" (or .png) -> the frame number. The camera id is matched literally: it
// comes from the user and may hold characters a regular expression would read as syntax.
std::optional<double> frameNumber(const std::string& name, const std::string& cam) {
  const std::string prefix = cam + "_";
  if (name.size() <= prefix.size() + 4 || name.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  const std::string ext = name.substr(name.size() - 4);
  if (ext != ".jpg" && ext != ".png") return std::nullopt;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - 4);
  if (digits.empty() || digits.size() > 15 || digits.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return std::stod(digits);
}

}  // namespace

Dataset importPanoptic(const PanopticImportOptions& options, const fs::path& output, const Progress& progress) {
  const fs::path& src = options.source;
  std::error_code ec;
  if (!fs::is_directory(src, ec))
    throw Error(src.string(), "", "", fs::exists(src, ec) ? "is not a folder (expected a Panoptic folder)" : "Panoptic folder not found");
  const fs::path calibration = src / "camera_parameters.json";
  if (!fs::is_regular_file(calibration, ec))
    throw Error(src.string(), "", "", "no camera_parameters.json (not a Panoptic folder)");
  if (!(options.fps > 0) || !std::isfinite(options.fps)) throw Error("", "", "fps", "expected a positive, finite frame rate");

  // Camera folders are named like "00_03" (panel_node); take every one present unless chosen.
  std::vector<std::string> cameras = options.cameras;
  static const std::regex camName(R"(\d{2}_\d{2})");
  if (cameras.empty()) {
    for (const auto& e : detail::listFolder(src))
      if (e.is_directory(ec) && std::regex_match(e.path().filename().string(), camName))
        cameras.push_back(e.path().filename().string());
    if (cameras.empty()) throw Error(src.string(), "", "", "no camera folders (like 00_03) found");
  }
  detail::checkCameraIds(cameras, "", "cameras");

  std::vector<CameraStream> streams;
  for (const std::string& cam : cameras) {
    const fs::path folder = src / cam;
    if (!fs::is_directory(folder, ec)) throw Error(src.string(), "camera \"" + cam + "\"", "", "no image folder " + folder.string());
    CameraStream s;
    s.camera = cam;
    for (const auto& e : detail::listFolder(folder, "camera \"" + cam + "\"")) {
      const std::string name = e.path().filename().string();
      if (!e.is_regular_file(ec)) continue;
      const auto frame = frameNumber(name, cam);
      if (frame) s.frames.push_back({*frame / options.fps, name});
    }
    if (s.frames.empty()) throw Error(folder.string(), "", "", "no frames named " + cam + "_<frame>.jpg");
    streams.push_back(std::move(s));
  }
  Rig rig = detail::readRigForCameras(calibration, cameras, "panoptic");

  // The frames of all cameras share frame numbers (hardware-synchronised).
  SyncOptions sync;
  sync.tolerance = 0.5 / options.fps;
  sync.targetRate = 0;
  SyncResult synced;
  try {
    synced = synchroniseStreams(streams, sync);
  } catch (const Error& e) {
    throw Error(src.string(), e.item(), e.field(), e.reason());
  }

  StagedFolder staged(output, {src});
  Dataset d;
  d.name = options.name.empty() ? "Panoptic " + src.filename().string() : options.name;
  d.source = "panoptic: " + fs::absolute(src).string();
  d.cameras = cameras;
  d.rig = rig;
  d.extra["import"] = {{"format", "panoptic"}, {"fps", options.fps}, {"images", options.images == ImageMode::Link ? "link" : "copy"}};
  std::size_t done = 0;
  detail::ImageSources sources;
  for (FrameSet f : synced.framesets) {
    progress.throwIfCancelled();
    for (auto& [cam, name] : f.images) {
      const std::string rel = "images/" + cam + "/" + name;
      detail::placeImage(src / cam / name, staged.path(), rel, options.images);
      sources[rel] = (src / cam / name).string();
      name = rel;
    }
    d.framesets.push_back(std::move(f));
    progress(++done, synced.framesets.size(), "importing");
  }
  return detail::finishImport(std::move(d), staged, sources);
}

}  // namespace mvreid
