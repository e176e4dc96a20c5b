#include "detection/detection_source.hpp"

#include <algorithm>
#include <cctype>

#include "util/error.hpp"

namespace mvreid {
namespace fs = std::filesystem;

std::vector<ViewCandidates> DetectionSource::views(int frameset) const {
  const auto it = framesets.find(frameset);
  if (it == framesets.end()) return std::vector<ViewCandidates>(cameras.size());
  return it->second;
}

namespace {
bool safeChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'; }
}  // namespace

std::string detectionSourceName(const std::string& detector, const std::string& layout) {
  std::string name = detector + "-" + layout;
  for (char& c : name)
    if (!safeChar(c)) c = '_';
  return name;
}

bool isDetectionSourceName(const std::string& name) {
  return !name.empty() && name.front() != '.' && std::all_of(name.begin(), name.end(), safeChar);
}

fs::path detectionSourcePath(const Dataset& dataset, const std::string& name) {
  return dataset.folder / kDetectionsFolder / (name + ".json");
}

std::vector<std::string> detectionSourceNames(const Dataset& dataset) {
  std::vector<std::string> names;
  std::error_code ec;
  const fs::path dir = dataset.folder / kDetectionsFolder;
  if (!fs::is_directory(dir, ec)) return names;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".json" && e.path().filename().string().front() != '.')
      names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolveDetectionSource(const Dataset& dataset, const std::string& name, const std::string& field) {
  const std::vector<std::string> names = detectionSourceNames(dataset);
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  const std::string where = (dataset.folder / kDetectionsFolder).string();
  if (names.empty())
    throw Error(where, "", field, "the dataset has no imported detections (mvreid import detections)");
  if (name.empty()) {
    if (names.size() > 1) throw Error(where, "", field, "several detection sources, choose one of " + known);
    return names.front();
  }
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw Error(where, "", field, "no detection source \"" + name + "\" (there are " + known + ")");
  return name;
}

}  // namespace mvreid
