#pragma once
// Replacing a dataset's calibration file by a refined calibration, never without a backup: the
// file is copied beside itself first (calibration.backup-1.json, -2, ... the first name free),
// then replaced atomically; undo puts the backup back. The studio's Calibration panel saves
// through it, only when asked.

#include <filesystem>
#include <string>

#include "dataset/dataset.hpp"
#include "geometry/camera.hpp"

namespace mvreid {

struct CalibrationReplacement {
  std::filesystem::path file;    // the dataset's calibration file, holding the new calibration
  std::filesystem::path backup;  // the file as it was
  std::string written;           // what was written (undo refuses a file changed since)
};

// Error naming the file for a rig whose cameras are not the dataset's (ids, in its order), or
// when the backup cannot be written (the calibration file is then untouched).
CalibrationReplacement replaceDatasetCalibration(const Dataset& dataset, const Rig& rig);

// Restores the backup over the file and removes the backup. Error naming the file when the
// backup is gone or the file no longer holds what replaceDatasetCalibration wrote (a later save
// or an edit elsewhere), leaving both as they are.
void undoCalibrationReplacement(const CalibrationReplacement& replacement);

}  // namespace mvreid
