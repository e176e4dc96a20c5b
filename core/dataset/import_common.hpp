#pragma once
// Pieces shared by the importers (internal to core/dataset).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dataset/dataset.hpp"
#include "dataset/importers.hpp"
#include "dataset/staged_folder.hpp"

namespace mvreid::detail {

// Reads a calibration (any format) and selects `ids` in that order; a camera missing from the
// calibration is an Error naming the file, the camera and the cameras that are there.
Rig readRigForCameras(const std::filesystem::path& calibration, const std::vector<std::string>& ids,
                      const std::string& format = "auto");

// Throws Error naming `field` when a camera id cannot be a folder name (it becomes images/<id>/)
// or appears twice.
void checkCameraIds(const std::vector<std::string>& ids, const std::string& file, const std::string& field);

// The entries of a folder (symbolic-link loops, permissions and the like are an Error naming the
// folder, never a raw filesystem exception).
std::vector<std::filesystem::directory_entry> listFolder(const std::filesystem::path& folder, const std::string& item = {});

// Puts one source image at root/relative (symbolic link to the absolute source, or a copy).
void placeImage(const std::filesystem::path& source, const std::filesystem::path& root, const std::string& relative,
                ImageMode mode);

bool isImageFile(const std::filesystem::path& path);

// Encodes `image` as JPEG (quality 95) at staged/relative; a failure (a full disk) is an Error
// naming `source`, the frame the image came from.
void writeStagedImage(const cv::Mat& image, const StagedFolder& staged, const std::string& relative,
                      const std::string& source);

// Where each image of the staged dataset came from (relative path -> the user's file, or a
// description such as `rec.bag: topic "/cam1/image" message 3`), for messages.
using ImageSources = std::map<std::string, std::string>;

// Saves the dataset into the staged folder, validates it there as loadDataset would, then
// commits. A validation error names the user's files, never the staging folder.
Dataset finishImport(Dataset dataset, StagedFolder& staged, const ImageSources& sources = {});

}  // namespace mvreid::detail
