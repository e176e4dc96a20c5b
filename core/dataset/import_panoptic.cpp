#include <algorithm>
#include <regex>

#include "dataset/import_common.hpp"
#include "dataset/importers.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace fs = std::filesystem;

Dataset importPanoptic(const PanopticImportOptions& options, const fs::path& output, const Progress& progress) {
  const fs::path& src = options.source;
  std::error_code ec;
  if (!fs::is_directory(src, ec)) throw Error(src.string(), "", "", "Panoptic folder not found");
  const fs::path calibration = src / "camera_parameters.json";
  if (!fs::is_regular_file(calibration, ec))
    throw Error(src.string(), "", "", "no camera_parameters.json (not a Panoptic folder)");
  if (!(options.fps > 0)) throw Error("", "", "fps", "must be positive");

  // Camera folders are named like "00_03" (panel_node); take every one present unless chosen.
  std::vector<std::string> cameras = options.cameras;
  static const std::regex camName(R"(\d{2}_\d{2})");
  if (cameras.empty()) {
    for (const auto& e : fs::directory_iterator(src))
      if (e.is_directory() && std::regex_match(e.path().filename().string(), camName))
        cameras.push_back(e.path().filename().string());
    std::sort(cameras.begin(), cameras.end());
    if (cameras.empty()) throw Error(src.string(), "", "", "no camera folders (like 00_03) found");
  }

  std::vector<CameraStream> streams;
  for (const std::string& cam : cameras) {
    const fs::path folder = src / cam;
    if (!fs::is_directory(folder, ec)) throw Error(src.string(), "camera \"" + cam + "\"", "", "no image folder " + folder.string());
    const std::regex frameName(cam + R"(_(\d+)\.(jpg|png))");
    CameraStream s;
    s.camera = cam;
    for (const auto& e : fs::directory_iterator(folder)) {
      std::smatch m;
      const std::string name = e.path().filename().string();
      if (!e.is_regular_file() || !std::regex_match(name, m, frameName)) continue;
      s.frames.push_back({std::stod(m[1].str()) / options.fps, name});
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

  StagedFolder staged(output);
  Dataset d;
  d.name = options.name.empty() ? "Panoptic " + src.filename().string() : options.name;
  d.source = "panoptic: " + fs::absolute(src).string();
  d.cameras = cameras;
  d.rig = rig;
  d.extra["import"] = {{"format", "panoptic"}, {"fps", options.fps}, {"images", options.images == ImageMode::Link ? "link" : "copy"}};
  std::size_t done = 0;
  for (FrameSet f : synced.framesets) {
    progress.throwIfCancelled();
    for (auto& [cam, name] : f.images) {
      const std::string rel = "images/" + cam + "/" + name;
      detail::placeImage(src / cam / name, staged.path(), rel, options.images);
      name = rel;
    }
    d.framesets.push_back(std::move(f));
    progress(++done, synced.framesets.size(), "importing");
  }
  return detail::finishImport(std::move(d), staged);
}

}  // namespace mvreid
