#pragma once
// The project's dataset: a folder holding dataset.json (cameras, calibration file, frame-sets
// with timestamps and one image per camera, persons), the calibration in the project's JSON,
// annotations.json and results. Paths inside the files are relative to the folder.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "geometry/camera.hpp"
#include "util/json_file.hpp"

namespace mvreid {

inline constexpr const char* kDatasetSchema = "mvreid.dataset";
inline constexpr int kDatasetVersion = 1;
inline constexpr const char* kDatasetFileName = "dataset.json";
// Label shown wherever a generated dataset appears.
inline constexpr const char* kSyntheticDemoLabel = "synthetic demo";

struct DatasetPerson {
  std::string id;                // what annotations refer to
  std::string name;              // shown instead of the id when set
  std::string description = {};  // clothing, role: what tells this person apart
  bool operator==(const DatasetPerson&) const = default;
};

// One image per camera taken at (nearly) the same time.
struct FrameSet {
  int index = 0;           // unique, stable across edits (annotations refer to it)
  double timestamp = 0.0;  // seconds
  std::map<std::string, std::string> images;  // camera id -> path relative to the dataset folder
};

struct Dataset {
  std::filesystem::path folder;  // where it was loaded from / saved to (not stored in the file)
  std::string name;
  std::string calibrationFile = "calibration.json";  // relative to the folder
  std::vector<std::string> cameras;                  // camera ids, in dataset order
  std::vector<FrameSet> framesets;                   // sorted by timestamp
  std::vector<DatasetPerson> persons;
  std::string synthetic;  // empty for real recordings, else the label (kSyntheticDemoLabel)
  std::string source;     // where it came from, e.g. "panoptic: /data/panoptic-demo"
  Json extra = Json::object();  // other top-level fields, kept on round trips
  Rig rig;                      // the calibration, cameras in the order of `cameras`

  std::filesystem::path imagePath(const FrameSet& frameset, const std::string& camera) const;
  const FrameSet* findFrameSet(int index) const;
  // Position of a frame-set index in `framesets`, or nullopt.
  std::optional<std::size_t> frameSetPosition(int index) const;
  std::optional<std::size_t> cameraIndex(const std::string& camera) const;
  const DatasetPerson* findPerson(const std::string& id) const;
  bool isSynthetic() const { return !synthetic.empty(); }
};

struct DatasetLoadOptions {
  bool checkImages = true;      // every referenced image must exist
  bool checkImageSizes = true;  // and have the calibrated size (header read, no decode)
};

// Loads and validates `folder/dataset.json` and its calibration. Throws Error naming the file,
// the item (frame-set, camera) and the field: missing images, cameras without calibration,
// image size mismatches, unsorted or duplicate timestamps, duplicate indices, wrong schema.
Dataset loadDataset(const std::filesystem::path& folder, const DatasetLoadOptions& options = {});

// The dataset.json content (without the rig) and back. `file` names the source in errors.
Json datasetToJson(const Dataset& dataset);
Dataset datasetFromJson(const Json& json, const std::string& file);

// Checks the dataset in memory (structure, calibration coverage and optionally the images
// under dataset.folder). Throws Error like loadDataset.
void validateDataset(const Dataset& dataset, const DatasetLoadOptions& options = {});

// Writes dataset.json and the calibration (atomic writes) into `folder` (created if needed).
void saveDataset(const Dataset& dataset, const std::filesystem::path& folder);

// Image size from the JPEG/PNG header (other formats: full decode). nullopt if unreadable.
std::optional<cv::Size> readImageSize(const std::filesystem::path& path);

// The frame-set indices in the dataset's order (what an index list may name).
std::vector<int> frameSetIndices(const Dataset& dataset);

// Decodes one image of a frame-set (BGR). Throws Error naming the file if it cannot be read.
cv::Mat loadDatasetImage(const Dataset& dataset, const FrameSet& frameset, const std::string& camera);

}  // namespace mvreid
