// mvreid calib: convert a calibration to the project's JSON, OpenCV YAML or aniposelib TOML; its
// subcommands refine or find one from the people in the scene (cli/calib_people.hpp).

#include <cstdio>
#include <iostream>
#include <sstream>

#include "calibration/calibration_io.hpp"
#include "cli/calib_people.hpp"
#include "cli/command.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid::cli {
namespace {

struct CalibOptions {
  std::string input, format = "auto", world = "first-camera", cameras, output, unit, to;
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
  if (!o.cameras.empty() && read.cameras.empty()) throw Error("", "", "--cameras", "no camera id given");
  // --unit is the input's; every output is in metres (as Pose2Sim and Caliscope write TOML).
  const double unit = o.unit.empty() ? 0.0 : lengthUnitFromName(o.unit, "--unit");
  read.metresPerUnit = unit;
  if (!o.to.empty() && o.to != "json" && o.to != "opencv" && o.to != "toml")
    throw Error("", "", "--to", "expected json, opencv or toml but got \"" + o.to + "\"");
  const Rig rig = readRig(o.input, read);
  const std::string text = calibrationText(rig, o.output, o.to);
  if (o.output == "-") {
    std::cout << text;  // the calibration alone, no summary
    return;
  }
  OutputTransaction files;
  files.stage(o.output, text);
  char line[160];
  std::snprintf(line, sizeof line, "%s: %zu cameras (%s, %s), world: %s\n", o.input.c_str(), rig.cameras.size(),
                rig.source.format.c_str(), rig.source.units.c_str(),
                rig.world == WorldFrame::FirstCamera ? "first camera" : "source");
  std::cout << line;
  for (const auto& c : rig.cameras) {
    const Eigen::Vector3d C = c.centre();
    std::string size = c.width > 0 ? std::to_string(c.width) + "x" + std::to_string(c.height) : "size unknown";
    std::snprintf(line, sizeof line, "%-12s %-12s centre %9.4f %9.4f %9.4f m\n", c.id.c_str(), size.c_str(), C.x(), C.y(),
                  C.z());
    std::cout << line;
  }
  commitOutputs(files);
}

void setupCalib(CLI::App& app) {
  auto opts = std::make_shared<CalibOptions>();
  auto* cmd = app.add_subcommand(
      "calib", "Convert a calibration into the project's JSON, OpenCV YAML or aniposelib TOML (by --to or extension); "
               "refine or find one from the people in the scene (calib refine, calib from-people)");
  // Required for the conversion only, not for the subcommands (checked in the callback).
  auto* input = cmd->add_option("--input", opts->input, "Calibration file");
  cmd->add_option("--format", opts->format,
                  "auto|opencv|openptrack|panoptic|campus|qualisys|json|toml|easymocap|jarvis (a folder for the last two)")
      ->capture_default_str();
  cmd->add_option("--unit", opts->unit,
                  "m|cm|mm: the input's translation unit where the file cannot say (toml, easymocap, jarvis)");
  cmd->add_option("--to", opts->to, "json|opencv|toml (default: by the output's extension)");
  cmd->add_option("--world", opts->world, "first-camera (the method's §2.1.1) or source")->capture_default_str();
  cmd->add_option("--cameras", opts->cameras, "Comma-separated camera ids to keep, in this order");
  cmd->add_option("--output", opts->output,
                  "Output file (.json own format, .yaml OpenCV, .toml aniposelib; - for standard output)")
      ->check(outputFile());
  addCalibPeopleCommands(*cmd);
  cmd->require_subcommand(0, 1);
  cmd->callback([opts, cmd, input]() {
    if (!cmd->get_subcommands().empty()) return;
    if (input->count() == 0) throw CLI::RequiredError("--input");
    if (opts->output.empty()) throw CLI::RequiredError("--output");
    runCalib(*opts);
  });
}

}  // namespace
MVREID_CLI_COMMAND(setupCalib);
}  // namespace mvreid::cli
