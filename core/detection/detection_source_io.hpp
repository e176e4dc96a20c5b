#pragma once
// The file of one detection source (schema "mvreid.detections", version 1):
//   {"schema", "version", "name", "format", "layout", "imported_from", "cameras": [...],
//    "report": {camera: {files, matched, unmatched, people, framesets_without, unmatched_frames}},
//    "framesets": [{"frameset": i, "views": [[{"score": s, "joints": [[x, y, c] | null] x 14}]]}]}
// with one "views" entry per camera, joints in the project's order and c the detector's
// confidence. Written atomically; reading names the file, frame-set, view and field of an error.

#include <filesystem>

#include "detection/detection_source.hpp"

namespace mvreid {

inline constexpr const char* kDetectionsSchema = "mvreid.detections";
inline constexpr int kDetectionsVersion = 1;

Json detectionSourceToJson(const DetectionSource& source);
DetectionSource detectionSourceFromJson(const Json& json, const std::string& file);

DetectionSource loadDetectionSource(const std::filesystem::path& path);
void saveDetectionSource(const DetectionSource& source, const std::filesystem::path& path);

}  // namespace mvreid
