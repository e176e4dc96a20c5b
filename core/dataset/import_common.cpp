#include "dataset/import_common.hpp"

#include <algorithm>
#include <cctype>

#include "calibration/calibration_io.hpp"
#include "util/error.hpp"

namespace mvreid::detail {
namespace fs = std::filesystem;

Rig readRigForCameras(const fs::path& calibration, const std::vector<std::string>& ids, const std::string& format) {
  std::error_code ec;
  if (!fs::is_regular_file(calibration, ec)) throw Error(calibration.string(), "", "", "calibration file not found");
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

void placeImage(const fs::path& source, const fs::path& root, const std::string& relative, ImageMode mode) {
  const fs::path target = root / relative;
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) throw Error(target.parent_path().string(), "", "", "cannot create folder: " + ec.message());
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

Dataset finishImport(Dataset dataset, StagedFolder& staged) {
  saveDataset(dataset, staged.path());
  // Validate in place before anything becomes visible: a broken import never lands.
  try {
    loadDataset(staged.path());
  } catch (const Error& e) {
    throw Error(staged.target().string(), e.item(), e.field(), e.reason());
  }
  staged.commit();
  dataset.folder = staged.target();
  return dataset;
}

}  // namespace mvreid::detail
