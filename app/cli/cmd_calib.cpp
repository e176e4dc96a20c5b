// mvreid calib: convert a calibration to the project's JSON (or OpenCV YAML).

#include <cstdio>
#include <iostream>
#include <sstream>

#include "calibration/calibration_io.hpp"
#include "cli/command.hpp"
#include "util/error.hpp"

namespace mvreid::cli {
namespace {

struct CalibOptions {
  std::string input, format = "auto", world = "first-camera", cameras, output;
};

std::vector<std::string> splitIds(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string id;
  while (std::getline(ss, id, ','))
    if (!id.empty()) out.push_back(id);
  return out;
}

void runCalib(const CalibOptions& o) {
  CalibrationReadOptions read;
  read.format = calibrationFormatFromName(o.format);
  if (o.world == "first-camera") {
    read.world = WorldFrame::FirstCamera;
  } else if (o.world == "source") {
    read.world = WorldFrame::Source;
  } else {
    throw Error("", "", "--world", "expected first-camera or source, got \"" + o.world + "\"");
  }
  read.cameras = splitIds(o.cameras);
  const Rig rig = readRig(o.input, read);
  const std::string ext = std::filesystem::path(o.output).extension().string();
  if (ext == ".yaml" || ext == ".yml") {
    writeRigOpenCv(rig, o.output);
  } else {
    writeRigJson(rig, o.output);
  }
  std::printf("%s: %zu cameras (%s, %s), world: %s\n", o.input.c_str(), rig.cameras.size(), rig.source.format.c_str(),
              rig.source.units.c_str(), rig.world == WorldFrame::FirstCamera ? "first camera" : "source");
  for (const auto& c : rig.cameras) {
    const Eigen::Vector3d C = c.centre();
    std::string size = c.width > 0 ? std::to_string(c.width) + "x" + std::to_string(c.height) : "size unknown";
    std::printf("%-12s %-12s centre %9.4f %9.4f %9.4f m\n", c.id.c_str(), size.c_str(), C.x(), C.y(), C.z());
  }
}

void setupCalib(CLI::App& app) {
  auto opts = std::make_shared<CalibOptions>();
  auto* cmd = app.add_subcommand("calib", "Convert a calibration file into the project's JSON (or OpenCV YAML by extension)");
  cmd->add_option("--input", opts->input, "Calibration file")->required();
  cmd->add_option("--format", opts->format, "auto|opencv|openptrack|panoptic|campus|qualisys|json")->capture_default_str();
  cmd->add_option("--world", opts->world, "first-camera (the method's §2.1.1) or source")->capture_default_str();
  cmd->add_option("--cameras", opts->cameras, "Comma-separated camera ids to keep, in this order");
  cmd->add_option("--output", opts->output, "Output file (.json own format, .yaml OpenCV)")->required();
  cmd->callback([opts]() { runCalib(*opts); });
}

}  // namespace
MVREID_CLI_COMMAND(setupCalib);
}  // namespace mvreid::cli
