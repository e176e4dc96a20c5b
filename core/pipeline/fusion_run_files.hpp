#pragma once
// Where fusion runs live as documents: the studio saves every run under the dataset's `runs/`
// folder (the CLI writes wherever --output says), names each after its time, method and
// detector, and lists the folder back; and a one-line description of a run's method, detector
// and options for lists and titles.

#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "fusion/fusion_result.hpp"

namespace mvreid {

inline constexpr const char* kRunsFolderName = "runs";

// The dataset's own folder of runs: `datasetFolder`/runs.
std::filesystem::path defaultFusionRunsFolder(const std::filesystem::path& datasetFolder);

// `runsFolder`/fusion-YYYYMMDD-HHMMSS-<series>-<detector>.json for a run started at `when`
// (local time), with "-2", "-3" ... before the extension when the name is taken.
std::filesystem::path newFusionRunPath(const std::filesystem::path& runsFolder, const FusionResults& results,
                                       std::time_t when);

// The .json files of `runsFolder`, by name (so by the time they were started); none if the
// folder does not exist.
std::vector<std::filesystem::path> listFusionRunFiles(const std::filesystem::path& runsFolder);

// e.g. "mre+flip k=10, pbd PARSE_model.mat 426x240 nms 0.1 10 candidates" or
// "best, simulated noise 4 px seed 1".
std::string describeFusionRun(const FusionResults& results);

}  // namespace mvreid
