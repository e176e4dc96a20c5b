#pragma once
// The file format of fusion results (fusion_result.hpp): per frame-set the people found, each
// with its 3D skeleton, the 2D skeletons per view (observed, reprojected, the view's best
// detection), per-joint and per-view reprojection errors, the chosen candidates, and the
// method, parameters and detector used.
// Written atomically as a run goes (FusionResultsWriter), so an interrupted run leaves a valid
// partial file ("complete": false).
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
//  With facing decided (core/facing), "facing": {"cues", "weights", ...} and per person
//  "facing": {"direction": [x, y, z] (the chest's, horizontal, world), "confidence": p, "swapped":
//  true when left and right were exchanged from fusion's labelling, "evidence": [{"cue": "face" |
//  "keypoints" | "nose" | "motion", "view", "detail", "direction": [x, y, z], "weight": log-odds}]}.
// Every field added since version 1 is optional, so older files read as they are.

#include <chrono>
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
// One element of "framesets" (the results' cameras name the views).
Json frameSetRecordToJson(const FrameSetFusionRecord& record, const std::vector<std::string>& cameras);
// Throws Error naming `file`, the item (frame-set, person, camera) and the field.
FusionResults fusionResultsFromJson(const Json& json, const std::string& file);
FusionResults loadFusionResults(const std::filesystem::path& path);
// Atomic (temporary file, fsync, rename).
void saveFusionResults(const FusionResults& results, const std::filesystem::path& path);

// The results file of a run as it grows, the same bytes saveFusionResults writes: each
// frame-set is serialised once (again only after changed()), and a save is skipped while the
// writes so far would take more than `maxShare` of the run's time (the file is rewritten whole,
// atomically, so a long run would otherwise spend most of it writing). A skipped save is made
// by the next one that is due or forced; every save leaves a valid file, as saveFusionResults.
class FusionResultsWriter {
public:
  explicit FusionResultsWriter(std::filesystem::path path, double maxShare = 0.1);
  // Frame-set `index` of the results differs from what was last written (or all of them).
  void changed(std::size_t index);
  void changedAll();
  // Writes `results` when due (the first save always is) or forced; true when it wrote.
  bool save(const FusionResults& results, bool force = false);
  // A save was skipped since the last write.
  bool pending() const { return pending_; }
  const std::filesystem::path& path() const { return path_; }

private:
  using Clock = std::chrono::steady_clock;
  bool due() const;
  std::filesystem::path path_;
  double maxShare_;
  std::vector<std::optional<std::string>> texts_;  // per frame-set, as written last
  bool written_ = false, pending_ = false;
  Clock::time_point lastEnd_;
  double lastSeconds_ = 0.0;
};

}  // namespace mvreid
