#pragma once
// Fused 3D people in other tools' formats:
// - OpenSim TRC (marker trajectories): a header of PathFileType, DataRate ... OrigNumFrames
//   lines, marker names over X/Y/Z columns, then per frame-set Frame# and Time and each joint's
//   X, Y, Z, tab-separated, metres; a missing joint is an empty field. OpenSim wants Y up: the
//   world is turned so the floor's up (FusionResults::floor, found under the people's ankles) is
//   +Y with Y = 0 on that floor; without a floor the rig's world is taken as a camera frame (y
//   down, z forward) and turned half a turn about X (Y = -y, Z = -z). The rate is the frame-sets'
//   (1 / median interval of their timestamps); a TRC holds one person.
// - anipose's wide CSV: per joint <joint>_x, _y, _z, _error (mean reprojection error, px) and
//   _ncams (views that triangulated it), then frameset, person, time; one row per frame-set and
//   person; missing values are NaN (pandas' reading of it). World coordinates as fused, metres.
// - EasyMocap's keypoints3d: per frame-set a list of {"id", "keypoints3d": [[x, y, z, c] x 14]}
//   in the project's joint order; a missing joint is [0, 0, 0, 0] (confidence 0 is EasyMocap's
//   "not found"), c = 1 for a triangulated joint.

#include <map>
#include <string>

#include "fusion/fusion_result.hpp"
#include "util/json_file.hpp"

namespace mvreid {

enum class ExportFormat { Trc, Csv, Json };
// "trc" | "csv" | "json"; Error naming `field` otherwise.
ExportFormat exportFormatFromName(const std::string& name, const std::string& field = "format");

struct TrcOptions {
  int person = 0;        // which person of each frame-set (its index in the frame-set)
  std::string fileName;  // written in the PathFileType line
};

// Throws Error when the results have fewer than one frame-set.
std::string toTrc(const FusionResults& results, const TrcOptions& options = {});
std::string toAniposeCsv(const FusionResults& results);
// File name ("000042.json", the frame-set index) -> contents.
std::map<std::string, Json> toEasyMocapKeypoints3d(const FusionResults& results);

// The fused people reprojected, as a COCO keypoint results file (a list of {image_id, file_name,
// category_id, keypoints: x, y, score per joint, score, frameset, camera, person}) for every view
// that observed the person; a joint without reprojection is 0, 0, 0 as COCO writes it. Image ids
// are those of `groundTruth` (exportCocoKeypoints of the same dataset) where it has the image, so
// COCO's evaluation can pair them, then numbered on after its largest.
Json toCocoResults(const FusionResults& results, const Dataset& dataset, const Json& groundTruth = Json());

// The TRC frame: world point -> OpenSim's Y-up coordinates (see above).
Eigen::Vector3d trcCoordinates(const FusionResults& results, const Eigen::Vector3d& world);

}  // namespace mvreid
