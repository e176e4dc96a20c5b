#pragma once
// 2D detections another tool made of a dataset (OpenPose, RTMPose/MMPose, Detectron2,
// DeepLabCut), mapped onto the 14 joints with their confidences and matched to frame-sets. A
// dataset keeps one file per source in its `detections/` folder, named after the detector and
// the layout ("openpose-body_25b"); the file format is in detection_source_io.hpp.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dataset/dataset.hpp"
#include "pose/pose_candidate.hpp"
#include "util/json_file.hpp"

namespace mvreid {

inline constexpr const char* kDetectionsFolder = "detections";

// How the detection files met the dataset's frame-sets, per camera.
struct DetectionMatchReport {
  int files = 0;       // detection files (or frames, for one-file formats) read
  int matched = 0;     // of them, with a frame-set
  int unmatched = 0;   // of them, for a frame the dataset has no frame-set of
  int people = 0;      // detections kept in matched frames
  int framesetsWithout = 0;       // frame-sets without a detection file of this camera
  std::vector<int> unmatchedFrames;  // the first few frame numbers without a frame-set
};

class DetectionSource {
public:
  std::string name;          // file name stem in detections/
  std::string format;        // openpose | coco | dlc
  std::string layout;        // body_25, ... or "mapping" (a user's body-part mapping)
  std::string importedFrom;  // absolute path of what was imported
  std::vector<std::string> cameras;               // view order of every per-view list
  std::map<int, std::vector<ViewCandidates>> framesets;  // frame-set index -> per view, best score first
  std::map<std::string, DetectionMatchReport> report;    // per camera

  // Per view the detections of a frame-set (empty lists when it has none).
  std::vector<ViewCandidates> views(int frameset) const;
};

// "<detector>-<layout>", safe as a file name.
std::string detectionSourceName(const std::string& detector, const std::string& layout);
// Letters, digits, '-', '_' and '.', not starting with '.': a file name in detections/.
bool isDetectionSourceName(const std::string& name);
std::filesystem::path detectionSourcePath(const Dataset& dataset, const std::string& name);
// The names of the sources stored in the dataset, sorted.
std::vector<std::string> detectionSourceNames(const Dataset& dataset);
// `name`, or the only source when it is empty; Error naming `field` when there is none, several
// (listing them) or no such source.
std::string resolveDetectionSource(const Dataset& dataset, const std::string& name, const std::string& field = "source");

}  // namespace mvreid
