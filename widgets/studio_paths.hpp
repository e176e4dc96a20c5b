#pragma once
// Where the studio finds things outside the dataset: the shared real data (for the built-in
// camera demo when no generated demo exists yet).

#include <filesystem>
#include <string>
#include <vector>

namespace mvreid {

// $MVREID_SHARED, else the source tree's ../shared as configured at build time.
std::filesystem::path sharedDataRoot();
// The Panoptic calibration shown when a demo folder holds no dataset, and its five cameras.
std::filesystem::path panopticDemoCalibration();
const std::vector<std::string>& panopticDemoCameras();

}  // namespace mvreid
