#pragma once
// The subcommands of `mvreid calib` that work from the people in the scene (core/calibration_refinement):
//   calib refine       bundle adjustment of a calibrated rig over a fusion run's people
//   calib from-people  extrinsics from intrinsics and the people (five-point pairs, spanning tree, bundle adjustment)
//   calib perturb      a calibration moved at random by given amounts (for measurements)
//   calib compare      two calibrations of the same cameras, after the gauge

#include <string>

#include <CLI/CLI.hpp>

#include "geometry/camera.hpp"

namespace mvreid::cli {

void addCalibPeopleCommands(CLI::App& calib);

// The calibration as the output's format wants it (by `to`, else by extension: .yaml/.yml OpenCV,
// .toml aniposelib, else the project's JSON), checked as the readers would check it.
std::string calibrationText(const Rig& rig, const std::string& output, const std::string& to = {});

}  // namespace mvreid::cli
