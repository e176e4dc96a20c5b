// Replacing a dataset's calibration: the old file is kept beside it byte for byte, undo brings it
// back, and nothing is replaced for a calibration of other cameras or undone over a later change.

#include <gtest/gtest.h>

#include "calibration/calibration_io.hpp"
#include "calibration_refinement/calibration_replacement.hpp"
#include "calibration_refinement/rig_comparison.hpp"
#include "support/test_support.hpp"
#include "synthetic/synthetic_demo.hpp"
#include "util/file_io.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

TEST(CalibrationReplacement, BackupThenUndo) {
  test::TempDir dir;
  DemoOptions o;
  o.framesets = 2;
  writeDemoDataset(dir / "demo", o);
  const Dataset d = loadDataset(dir / "demo");
  const fs::path file = dir / "demo" / "calibration.json";
  const std::string original = readFileBytesNotAnInput(file);
  RigPerturbation p;
  p.rotationDegrees = 1;
  const Rig moved = perturbRig(d.rig, p);

  const CalibrationReplacement first = replaceDatasetCalibration(d, moved);
  EXPECT_EQ(first.file, file);
  EXPECT_EQ(first.backup, dir / "demo" / "calibration.backup-1.json");
  EXPECT_EQ(readFileBytesNotAnInput(first.backup), original);
  const Rig saved = loadDataset(dir / "demo").rig;
  for (std::size_t c = 0; c < moved.cameras.size(); ++c) EXPECT_LT((saved.cameras[c].R - moved.cameras[c].R).norm(), 1e-12);

  // A second save keeps the first backup and makes another.
  const CalibrationReplacement second = replaceDatasetCalibration(d, d.rig);
  EXPECT_EQ(second.backup, dir / "demo" / "calibration.backup-2.json");
  // Undoing the first now would lose the second: refused, both files stay.
  EXPECT_NE(test::errorText([&] { undoCalibrationReplacement(first); }).find("changed since it was saved"), std::string::npos);
  EXPECT_TRUE(fs::exists(first.backup));
  undoCalibrationReplacement(second);
  EXPECT_FALSE(fs::exists(second.backup));
  undoCalibrationReplacement(first);
  EXPECT_EQ(readFileBytesNotAnInput(file), original);
  EXPECT_FALSE(fs::exists(first.backup));
  EXPECT_NE(test::errorText([&] { undoCalibrationReplacement(first); }).find("is gone"), std::string::npos);
}

TEST(CalibrationReplacement, OtherCamerasAreRefusedAndNothingIsWritten) {
  test::TempDir dir;
  DemoOptions o;
  o.framesets = 2;
  writeDemoDataset(dir / "demo", o);
  const Dataset d = loadDataset(dir / "demo");
  const std::string original = readFileBytesNotAnInput(dir / "demo" / "calibration.json");
  Rig other = d.rig;
  other.cameras.pop_back();
  EXPECT_NE(test::errorText([&] { replaceDatasetCalibration(d, other); }).find("cameras are not the dataset's"), std::string::npos);
  EXPECT_EQ(readFileBytesNotAnInput(dir / "demo" / "calibration.json"), original);
  EXPECT_FALSE(fs::exists(dir / "demo" / "calibration.backup-1.json"));
}

}  // namespace
}  // namespace mvreid
