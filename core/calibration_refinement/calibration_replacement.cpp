#include "calibration_refinement/calibration_replacement.hpp"

#include <system_error>

#include "calibration/calibration_io.hpp"
#include "util/error.hpp"
#include "util/file_io.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace fs = std::filesystem;

CalibrationReplacement replaceDatasetCalibration(const Dataset& dataset, const Rig& rig) {
  CalibrationReplacement r;
  r.file = dataset.folder / dataset.calibrationFile;
  if (rig.ids() != dataset.cameras)
    throw Error(r.file.string(), "", "cameras", "the new calibration's cameras are not the dataset's");
  validateRig(rig, r.file.string());
  const std::string before = readFileBytesNotAnInput(r.file);
  std::error_code ec;
  for (int n = 1;; ++n) {
    r.backup = r.file.parent_path() / (r.file.stem().string() + ".backup-" + std::to_string(n) + r.file.extension().string());
    if (!fs::exists(r.backup, ec)) break;
    if (n == 10000) throw Error(r.file.string(), "", "", "no free name for a backup beside it");
  }
  writeFileAtomic(r.backup, before);
  r.written = dumpJson(rigToJson(rig)) + "\n";
  writeFileAtomic(r.file, r.written);
  return r;
}

void undoCalibrationReplacement(const CalibrationReplacement& r) {
  std::error_code ec;
  if (!fs::exists(r.backup, ec)) throw Error(r.file.string(), "", "", "its backup " + r.backup.string() + " is gone");
  if (readFileBytesNotAnInput(r.file) != r.written)
    throw Error(r.file.string(), "", "", "changed since it was saved; the previous calibration stays in " + r.backup.string());
  writeFileAtomic(r.file, readFileBytesNotAnInput(r.backup));
  fs::remove(r.backup, ec);
}

}  // namespace mvreid
