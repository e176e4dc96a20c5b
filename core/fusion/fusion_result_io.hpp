#pragma once
// The file format of fusion results (fusion_result.hpp): per frame-set the people found, each
// with its 3D skeleton, the 2D skeletons per view (observed, reprojected, the view's best
// detection), per-joint and per-view reprojection errors, the chosen candidates, and the
// method, parameters and detector used.
// Written atomically after every frame-set, so an interrupted run leaves a valid partial file
// ("complete": false).
//
// {"schema": "mvreid.fusion_results", "version": 1, "dataset": ..., "detector": "simulated",
//  "detector_options": {...}, "fusion": {"method": "mre", "k": 10, ...}, "cameras": [...],
//  "complete": true, "framesets": [{"frameset": 0, "timestamp": s, "people": [{"person": 0, "skeleton3d":
//  {"head": [x, y, z] | null, ...}, "total_error_px": ..., "views": {"cam1": {"used": true,
//  "candidate": 3, "mirrored": false, "centroid": false, "observed": {...}, "reprojected": {...},
//  "best_detection": {...}, "error_px": {"head": e | null, ...}, "error_sum_px": ...,
//  "observed_confidence": {"head": c | null, ...} for detectors that give confidences,
//  "excluded": ["left_ankle", ...] observations robust joints left out of triangulation}},
//  with tracking: "track": id, "interpolated": [joints filled from the track], "filled": true for
//  a person filled into a gap}]}],
//  "ranks": N when N processes (the ranks of an MPI job) shared the run,
//  and once complete "floor": {"normal": [x, y, z], "offset_m": d, "ankles": n} (see floor_plane)
//  and, with tracking, "tracking": {options..., "tracks": [{"track", "first_frameset",
//  "last_frameset", "framesets", "filled", "bone_length_m": {"right_shoulder-right_elbow": m, ...},
//  "bone_cv_fused": {...}, "bone_cv": {...}, "reprojection_px": {"fused": px, "tracked": px}}]}.
// Every field added since version 1 is optional, so older files read as they are.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fusion/fusion_result.hpp"
#include "util/json_file.hpp"

namespace mvreid {

inline constexpr const char* kFusionResultsSchema = "mvreid.fusion_results";
inline constexpr int kFusionResultsVersion = 1;

Json fusionResultsToJson(const FusionResults& results);
// Throws Error naming `file`, the item (frame-set, person, camera) and the field.
FusionResults fusionResultsFromJson(const Json& json, const std::string& file);
FusionResults loadFusionResults(const std::filesystem::path& path);
// Atomic (temporary file, fsync, rename).
void saveFusionResults(const FusionResults& results, const std::filesystem::path& path);

}  // namespace mvreid
