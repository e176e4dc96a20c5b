#pragma once
// Calibration files in and out. Every reader converts its format's convention and units
// into the project's (world-to-camera R, t in metres; OpenCV distortion) and records the
// source convention in Rig::source. Errors name the file, the camera and the field.

#include <filesystem>
#include <string>
#include <vector>

#include "geometry/camera.hpp"

namespace mvreid {

enum class CalibrationFormat { Auto, OpenCv, OpenPTrack, Panoptic, Campus, Qualisys, Json };

CalibrationFormat calibrationFormatFromName(const std::string& name);  // throws Error for unknown names
std::string calibrationFormatName(CalibrationFormat format);

// Guesses the format from the file's content (and extension); throws Error if unknown.
CalibrationFormat detectCalibrationFormat(const std::filesystem::path& path);

struct CalibrationReadOptions {
  CalibrationFormat format = CalibrationFormat::Auto;
  WorldFrame world = WorldFrame::Source;  // FirstCamera re-expresses the rig in camera 1's frame
  std::vector<std::string> cameras;       // if non-empty: select and order these ids
};

Rig readRig(const std::filesystem::path& path, const CalibrationReadOptions& options = {});

// The project's own JSON (schema "mvreid.calibration", version 1).
Rig readRigJson(const std::filesystem::path& path);
void writeRigJson(const Rig& rig, const std::filesystem::path& path);
// OpenCV FileStorage YAML: `cameras` sequence of maps with name, image_width, image_height,
// camera_matrix, distortion_coefficients, R (or rvec), t (metres).
Rig readRigOpenCv(const std::filesystem::path& path);
void writeRigOpenCv(const Rig& rig, const std::filesystem::path& path);

Rig readRigPanoptic(const std::filesystem::path& path);
Rig readRigCampus(const std::filesystem::path& path);
Rig readRigQualisys(const std::filesystem::path& path);
Rig readRigOpenPTrack(const std::filesystem::path& path);

// Checks every camera: finite values, K with positive focal lengths, R a rotation,
// image size positive, ids unique, centres within `maxDistanceMetres` of the origin
// (catches unit mistakes). Throws Error naming file, camera and field.
void validateRig(const Rig& rig, const std::string& file, double maxDistanceMetres = 1000.0);

}  // namespace mvreid
