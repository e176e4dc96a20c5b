#include "pipeline/fusion_run_files.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "fusion/fusion_evaluation.hpp"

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

std::string number(const Json& j) {
  if (!j.is_number()) return j.is_string() ? j.get<std::string>() : j.dump();
  char text[32];
  std::snprintf(text, sizeof text, "%g", j.get<double>());
  return text;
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
  std::string text = fusionSeriesName(results);
  if (results.options.robustJoints) text += "+robust-joints";
  if (results.options.method != FusionMethod::BestDetections) text += " k=" + std::to_string(results.options.k);
  if (results.up) text += " up " + worldAxisName(*results.up);
  if (results.minViews > 0) text += " min views " + std::to_string(results.minViews);
  if (!results.hiddenPairs) text += " no hidden pairs";
  if (results.tracking.is_object()) {
    text += " tracked";
    const Json& t = results.tracking;
    if (t.contains("filter") && t["filter"].is_string() && t["filter"] != "none") text += " " + t["filter"].get<std::string>();
    if (t.contains("bone_prior") && t["bone_prior"] == true) text += " bone prior";
    if (t.contains("consistent_facing") && t["consistent_facing"] == true) text += " consistent facing";
  }
  text += ", " + results.detector;
  const Json& d = results.detectorOptions;
  if (!d.is_object()) return text;
  if (results.detector == "pbd") {
    if (d.contains("model")) text += " " + number(d["model"]);
    if (d.contains("target_width") && d.contains("target_height"))
      text += " " + number(d["target_width"]) + "x" + number(d["target_height"]);
    // Several detection sizes (one, the default 1, says nothing).
    if (d.contains("scales") && d["scales"].is_array() && d["scales"].size() > 1) {
      text += " scales ";
      for (std::size_t i = 0; i < d["scales"].size(); ++i) text += (i ? "," : "") + number(d["scales"][i]);
    }
    if (d.contains("nms")) text += d["nms"].is_null() ? " no nms" : " nms " + number(d["nms"]);
    if (d.contains("candidates")) text += " " + number(d["candidates"]) + " candidates";
  } else {
    if (d.contains("noise_pixels")) text += " noise " + number(d["noise_pixels"]) + " px";
    if (d.contains("seed")) text += " seed " + number(d["seed"]);
  }
  return text;
}

}  // namespace mvreid
