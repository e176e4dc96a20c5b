#pragma once
// Pieces shared by the importers (internal to core/dataset).

#include <filesystem>
#include <string>
#include <vector>

#include "dataset/dataset.hpp"
#include "dataset/importers.hpp"
#include "dataset/staged_folder.hpp"

namespace mvreid::detail {

// Reads a calibration (any format) and selects `ids` in that order; a camera missing from the
// calibration is an Error naming the file, the camera and the cameras that are there.
Rig readRigForCameras(const std::filesystem::path& calibration, const std::vector<std::string>& ids,
                      const std::string& format = "auto");

// Puts one source image at root/relative (symbolic link to the absolute source, or a copy).
void placeImage(const std::filesystem::path& source, const std::filesystem::path& root, const std::string& relative,
                ImageMode mode);

bool isImageFile(const std::filesystem::path& path);

// Saves the dataset into the staged folder, validates it there as loadDataset would, then commits.
Dataset finishImport(Dataset dataset, StagedFolder& staged);

}  // namespace mvreid::detail
