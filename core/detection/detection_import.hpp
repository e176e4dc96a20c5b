#pragma once
// Reading other tools' 2D detections into a DetectionSource of a dataset:
// - openpose: a folder per camera (`<camera>_json/` or `<camera>/`) of OpenPose JSON files, one
//   per video frame (the frame number is the last number in the file name), several people per
//   file (`people[].pose_keypoints_2d`, x, y, confidence per keypoint). RTMPose/MMPose write the
//   same through Pose2Sim with the halpe_26 or coco_17 layouts.
// - coco: a COCO keypoint results file (a list of {image_id or file_name, keypoints as x, y,
//   score triples, score}), as MMPose and Detectron2 write; image_id is looked up in the COCO
//   file of the images (`images`: id, file_name). The camera is the file name's folder or
//   prefix, the frame the last number of its name.
// - dlc: DeepLabCut CSV files, one per camera named after it (`cam01DLC_resnet50_....csv`):
//   header rows scorer, [individuals,] bodyparts, coords (x, y, likelihood), then one row per
//   frame (its index or image path first); the multi-animal variant has one person per
//   individual. Body parts map onto joints through a mapping file (JSON: joint name -> body
//   part name, or a list of names whose midpoint it is), or by name when they are the joints'.
// Frames are matched to frame-sets per camera by frame number: the last number in the name of
// the camera's image in each frame-set, or, when the dataset's images carry none, the frame-set
// whose timestamp is within half a frame of frame / fps. Detections of frames without a
// frame-set are counted and reported, never silently dropped.

#include <filesystem>
#include <optional>
#include <string>

#include "dataset/dataset.hpp"
#include "detection/detection_source.hpp"
#include "detection/keypoint_layout.hpp"
#include "util/progress.hpp"

namespace mvreid {

enum class DetectionFormat { OpenPose, Coco, Dlc };

// "openpose" | "coco" | "dlc"; anything else is an Error naming `field`.
DetectionFormat detectionFormatFromName(const std::string& name, const std::string& field = "format");
std::string detectionFormatName(DetectionFormat format);

struct DetectionImportOptions {
  DetectionFormat format = DetectionFormat::OpenPose;
  std::optional<KeypointLayout> layout;  // openpose, coco: required (never guessed from a count)
  std::filesystem::path input;           // folder (openpose, dlc) or file (coco)
  std::filesystem::path mapping;         // dlc: body part -> joint mapping (JSON)
  std::filesystem::path images;          // coco: the COCO file with the images the results refer to
  std::string name;                      // source name; default "<format>-<layout>"
  double fps = 0;                        // for matching by timestamp; 0 = the frame rate the dataset recorded
};

// Reads the detections and matches them to the dataset's frame-sets. Throws Error naming the
// file, the item (person, row) and the field of bad input; never writes.
DetectionSource importDetections(const Dataset& dataset, const DetectionImportOptions& options,
                                 const Progress& progress = {});

}  // namespace mvreid
