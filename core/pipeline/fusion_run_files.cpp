#include "pipeline/fusion_run_files.hpp"

#include <algorithm>
#include <cctype>

#include "evaluation/fusion_evaluation.hpp"
#include "pipeline/fusion_run_options.hpp"

namespace mvreid {
namespace {

// Letters, digits and '-' only, so the name is safe on every file system.
std::string fileNamePart(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += c;
    else if (c == '+') out += "-";
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "run" : out;
}

}  // namespace

std::filesystem::path defaultFusionRunsFolder(const std::filesystem::path& datasetFolder) {
  return datasetFolder / kRunsFolderName;
}

std::filesystem::path newFusionRunPath(const std::filesystem::path& folder, const FusionResults& results,
                                       std::time_t when) {
  std::tm local{};
  localtime_r(&when, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  const std::string stem = std::string("fusion-") + stamp + "-" + fileNamePart(fusionSeriesName(results)) + "-" +
                           fileNamePart(results.detector);
  std::filesystem::path path = folder / (stem + ".json");
  for (int n = 2; std::filesystem::exists(path); ++n) path = folder / (stem + "-" + std::to_string(n) + ".json");
  return path;
}

std::vector<std::filesystem::path> listFusionRunFiles(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return out;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
    if (entry.is_regular_file(ec) && entry.path().extension() == ".json") out.push_back(entry.path());
  // By name, a "-2", "-3" ... counter (a run started in the same second) after its first.
  auto key = [](const std::filesystem::path& p) {
    const std::string stem = p.stem().string();
    const auto dash = stem.find_last_of('-');
    const bool counted = dash != std::string::npos && dash > 0 && dash + 1 < stem.size() && stem.size() - dash <= 7 &&
                         stem.find_first_not_of("0123456789", dash + 1) == std::string::npos &&
                         !std::isdigit(static_cast<unsigned char>(stem[dash - 1]));
    return counted ? std::make_pair(stem.substr(0, dash), std::stoi(stem.substr(dash + 1))) : std::make_pair(stem, 1);
  };
  std::sort(out.begin(), out.end(), [&](const auto& a, const auto& b) { return key(a) < key(b); });
  return out;
}

std::string describeFusionRun(const FusionResults& results) {
  return fusionRunOptionSet().describe(fusionRunOptionsOf(results));
}

}  // namespace mvreid
