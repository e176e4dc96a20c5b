#pragma once
// Calibration files in and out. Every reader converts its format's convention and units
// into the project's (world-to-camera R, t in metres; OpenCV distortion) and records the
// source convention in Rig::source. Errors name the file, the camera and the field.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry/camera.hpp"

namespace mvreid {

enum class CalibrationFormat { Auto, OpenCv, OpenPTrack, Panoptic, Campus, Qualisys, Json, Toml, EasyMocap, Jarvis };

CalibrationFormat calibrationFormatFromName(const std::string& name);  // throws Error for unknown names
std::string calibrationFormatName(CalibrationFormat format);

// Guesses the format from the file's content (and extension; a folder is EasyMocap's when it
// holds intri.yml, else JARVIS'); throws Error if unknown.
CalibrationFormat detectCalibrationFormat(const std::filesystem::path& path);

struct CalibrationReadOptions {
  CalibrationFormat format = CalibrationFormat::Auto;
  WorldFrame world = WorldFrame::Source;  // FirstCamera re-expresses the rig in camera 1's frame
  std::vector<std::string> cameras;       // if non-empty: select and order these ids
  // Metres per unit of the file's translations, for formats whose files cannot say (toml,
  // easymocap, jarvis); 0 = the format's usual unit (toml, easymocap: metres; jarvis: millimetres).
  double metresPerUnit = 0;
};

// "m", "cm", "mm" -> metres per unit; Error naming `field` otherwise.
double lengthUnitFromName(const std::string& name, const std::string& field = "unit");
// "metres", "centimetres", "millimetres" or "<x> m per unit", as recorded in Rig::source.units.
std::string lengthUnitName(double metresPerUnit);

Rig readRig(const std::filesystem::path& path, const CalibrationReadOptions& options = {});

// The project's own JSON (schema "mvreid.calibration", version 1).
Rig readRigJson(const std::filesystem::path& path);
void writeRigJson(const Rig& rig, const std::filesystem::path& path);
nlohmann::json rigToJson(const Rig& rig);
// OpenCV FileStorage YAML: `cameras` sequence of maps with name, image_width, image_height,
// camera_matrix, distortion_coefficients, R (or rvec), t (metres).
Rig readRigOpenCv(const std::filesystem::path& path);
void writeRigOpenCv(const Rig& rig, const std::filesystem::path& path);
std::string rigOpenCvText(const Rig& rig);

Rig readRigPanoptic(const std::filesystem::path& path);
Rig readRigCampus(const std::filesystem::path& path);
Rig readRigQualisys(const std::filesystem::path& path);
Rig readRigOpenPTrack(const std::filesystem::path& path);

// aniposelib's TOML (anipose, Pose2Sim, FreeMoCap, Caliscope): [cam_N] tables with name, size,
// matrix, distortions, rotation (Rodrigues), translation (world-to-camera), fisheye.
// Translations are in the calibrating tool's unit: Pose2Sim and Caliscope write metres, anipose
// the board's unit (usually millimetres: metresPerUnit 0.001).
Rig readRigToml(const std::filesystem::path& path, double metresPerUnit = 1.0);
// Cameras in rig order as [cam_0], [cam_1], ..., then [metadata] (as Pose2Sim writes it).
void writeRigToml(const Rig& rig, const std::filesystem::path& path, double metresPerUnit = 1.0);
std::string rigTomlText(const Rig& rig, const std::string& file, double metresPerUnit = 1.0);
// EasyMocap's intri.yml (names, K_<name>, dist_<name>, optional H_/W_) and extri.yml beside it
// (R_<name> Rodrigues or Rot_<name>, T_<name>), world-to-camera; `path` is either file or their folder.
Rig readRigEasyMocap(const std::filesystem::path& path, double metresPerUnit = 1.0);
// JARVIS: a folder of per-camera OpenCV YAML files (<camera>.yaml) with intrinsicMatrix and R
// stored transposed (MATLAB's row-vector convention), distortionCoefficients and T.
Rig readRigJarvis(const std::filesystem::path& path, double metresPerUnit = 0.001);

// Checks every camera: finite values, K with positive focal lengths, R a rotation,
// image size positive, ids unique, centres within `maxDistanceMetres` of the origin
// (catches unit mistakes). Throws Error naming file, camera and field.
void validateRig(const Rig& rig, const std::string& file, double maxDistanceMetres = 1000.0);

}  // namespace mvreid
