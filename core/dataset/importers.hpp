#pragma once
// Importers: each turns a recording into a dataset folder (dataset.json, calibration.json,
// images), written all-or-nothing (StagedFolder). Errors name the source file and field.

#include <filesystem>
#include <string>
#include <vector>

#include "dataset/dataset.hpp"
#include "dataset/synchronisation.hpp"
#include "util/progress.hpp"

namespace mvreid {

// How imported images reach the dataset folder.
enum class ImageMode { Link, Copy };  // Link = symbolic links to the source files

// One folder per camera (folder name = camera id unless `cameraIds` is given).
struct FolderImportOptions {
  std::vector<std::filesystem::path> cameraFolders;
  std::vector<std::string> cameraIds;    // optional, same length as cameraFolders
  std::filesystem::path calibration;     // any format readRig understands
  // "filename": the last number in the file name, times `timeScale` (e.g. 1e-3 for ms);
  // "csv": `timestampsCsv` with rows camera,file,timestamp (file relative to its camera folder);
  // "mtime": file modification times.
  std::string timestamps = "filename";
  double timeScale = 1.0;
  std::filesystem::path timestampsCsv;
  SyncOptions sync;
  std::string name;
  ImageMode images = ImageMode::Link;
};
Dataset importFolders(const FolderImportOptions& options, const std::filesystem::path& output,
                      const Progress& progress = {});

// CMU Panoptic layout: <source>/<cam>/<cam>_<frame>.jpg and camera_parameters.json.
struct PanopticImportOptions {
  std::filesystem::path source;
  std::vector<std::string> cameras;  // empty = every camera folder present
  double fps = 29.97;                // HD cameras; timestamp = frame / fps
  std::string name;
  ImageMode images = ImageMode::Link;
};
Dataset importPanoptic(const PanopticImportOptions& options, const std::filesystem::path& output,
                       const Progress& progress = {});

// Pose2Sim recording: <source>/videos/*.mp4 and <source>/calibration/*.qca.txt (Qualisys).
struct Pose2SimImportOptions {
  std::filesystem::path source;
  int every = 30;     // keep every n-th frame
  int maxFrames = 0;  // frame-sets to keep, 0 = all
  std::string name;
};
Dataset importPose2Sim(const Pose2SimImportOptions& options, const std::filesystem::path& output,
                       const Progress& progress = {});

}  // namespace mvreid
