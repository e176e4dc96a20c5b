// Every calibration reader on the same bytes: each must either return a valid rig or
// throw mvreid::Error, never crash, hang or throw anything else.

#include <cstdint>

#include "calibration/calibration_io.hpp"
#include "fuzz_input.hpp"
#include "util/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mvreid;
  const auto json = fuzz::writeInput("calibration.json", data, size);
  const auto yaml = fuzz::writeInput("calibration.yaml", data, size);
  const auto qca = fuzz::writeInput("calibration.qca.txt", data, size);
  const auto toml = fuzz::writeInput("calibration.toml", data, size);
  auto attempt = [](auto&& read) {
    try {
      const Rig rig = read();
      validateRig(rig, "fuzz");
    } catch (const Error&) {
    }
  };
  attempt([&] { return readRig(json); });
  attempt([&] { return readRigJson(json); });
  attempt([&] { return readRigPanoptic(json); });
  attempt([&] { return readRigCampus(json); });
  attempt([&] { return readRigQualisys(qca); });
  attempt([&] { return readRigOpenCv(yaml); });
  attempt([&] { return readRigOpenPTrack(yaml); });
  attempt([&] { return readRigToml(toml); });
  return 0;
}
