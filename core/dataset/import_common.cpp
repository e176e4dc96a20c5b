#include "dataset/import_common.hpp"

#include <algorithm>
#include <cctype>
#include <set>


#include "calibration/calibration_io.hpp"
#include "util/file_io.hpp"
#include "util/error.hpp"
#include "util/image_file.hpp"
#include "util/path_name.hpp"

namespace mvreid::detail {
namespace fs = std::filesystem;

Rig readRigForCameras(const fs::path& calibration, const std::vector<std::string>& ids, const std::string& format) {
  CalibrationReadOptions options;
  options.format = calibrationFormatFromName(format);
  const Rig all = readRig(calibration, options);
  for (const std::string& id : ids) {
    if (all.indexOf(id)) continue;
    std::string have;
    for (const std::string& c : all.ids()) have += (have.empty() ? "" : ", ") + c;
    throw Error(calibration.string(), "camera \"" + id + "\"", "",
                "not in the calibration (it has: " + (have.empty() ? std::string("no cameras") : have) + ")");
  }
  return selectCameras(all, ids);
}

void checkCameraIds(const std::vector<std::string>& ids, const std::string& file, const std::string& field) {
  std::set<std::string> seen;
  for (const std::string& id : ids) {
    checkPathName(id, file, "camera \"" + id + "\"", field);
    if (!seen.insert(id).second) throw Error(file, "camera \"" + id + "\"", field, "appears twice");
  }
}

std::vector<fs::directory_entry> listFolder(const fs::path& folder, const std::string& item) {
  std::vector<fs::directory_entry> out;
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  for (; !ec && it != fs::directory_iterator(); it.increment(ec)) out.push_back(*it);
  if (ec) throw Error(folder.string(), item, "", "cannot list the folder: " + ec.message());
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path() < b.path(); });
  return out;
}

void placeImage(const fs::path& source, const fs::path& root, const std::string& relative, ImageMode mode) {
  const fs::path target = root / relative;
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) throw Error(source.string(), "", "", "cannot create its folder in the dataset: " + ec.message());
  if (mode == ImageMode::Link) {
    fs::create_symlink(fs::absolute(source), target, ec);
  } else {
    fs::copy_file(source, target, fs::copy_options::overwrite_existing, ec);
  }
  if (ec) throw Error(source.string(), "", "", "cannot " + std::string(mode == ImageMode::Link ? "link" : "copy") +
                                                   " into the dataset: " + ec.message());
}

bool isImageFile(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png" || ext == ".bmp" || ext == ".tif" || ext == ".tiff";
}

void writeStagedImage(const cv::Mat& image, const StagedFolder& staged, const std::string& relative,
                      const std::string& source) {
  const std::string jpeg = encodeJpeg(image, 95, source);
  const fs::path path = staged.path() / relative;
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) throw Error(source, "", "", "cannot create its folder in the dataset: " + ec.message());
  try {
    writeFileBytes(path, jpeg);
  } catch (const Error& e) {
    throw Error(source, "", "", "cannot write it into the dataset (" + e.reason() + ")");
  }
}

namespace {

// Every mention of the staging folder in `text` as the user knows it: an image as its source,
// anything else under the output folder's name.
std::string userText(std::string text, const StagedFolder& staged, const ImageSources& sources) {
  const std::string staging = staged.path().string();
  if (text.find(staging) == std::string::npos) return text;
  for (const auto& [relative, source] : sources) {
    const std::string inStaging = (staged.path() / relative).string();
    for (std::size_t at = text.find(inStaging); at != std::string::npos; at = text.find(inStaging, at + source.size()))
      text.replace(at, inStaging.size(), source);
  }
  const std::string target = staged.target().string();
  for (std::size_t at = text.find(staging); at != std::string::npos; at = text.find(staging, at + target.size()))
    text.replace(at, staging.size(), target);
  return text;
}

}  // namespace

Dataset finishImport(Dataset dataset, StagedFolder& staged, const ImageSources& sources) {
  saveDataset(dataset, staged.path());
  // Validate in place before anything becomes visible: a broken import never lands.
  try {
    loadDataset(staged.path());
  } catch (const Error& e) {
    // An image the dataset cannot use is named by where it came from.
    for (const FrameSet& f : dataset.framesets) {
      if (e.item() != "frame-set " + std::to_string(f.index)) continue;
      for (const auto& [camera, relative] : f.images) {
        const auto source = sources.find(relative);
        if (e.field() != "images." + camera || source == sources.end()) continue;
        throw Error(source->second, e.item() + ", camera \"" + camera + "\"", "", userText(e.reason(), staged, sources));
      }
    }
    throw Error(userText(e.file(), staged, sources), e.item(), e.field(), userText(e.reason(), staged, sources));
  }
  staged.commit();
  dataset.folder = staged.target();
  return dataset;
}

}  // namespace mvreid::detail
