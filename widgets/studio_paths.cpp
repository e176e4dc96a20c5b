#include "studio_paths.hpp"

#include <cstdlib>

namespace mvreid {

std::filesystem::path sharedDataRoot() {
  if (const char* env = std::getenv("MVREID_SHARED"); env && *env) {
    return env;
  }
#ifdef MVREID_WIDGETS_SHARED_DIR
  return MVREID_WIDGETS_SHARED_DIR;
#else
  return {};
#endif
}

std::filesystem::path panopticDemoCalibration() {
  return sharedDataRoot() / "data" / "panoptic-demo" / "camera_parameters.json";
}

const std::vector<std::string>& panopticDemoCameras() {
  static const std::vector<std::string> ids{"00_03", "00_06", "00_12", "00_13", "00_23"};
  return ids;
}

}  // namespace mvreid
