// The readers of other tools' files added with the detection import and the calibrations of
// EasyMocap and JARVIS, on the same bytes: OpenPose JSON (one file of a camera's folder), a COCO
// keypoint results file (with its images file), a DeepLabCut CSV, EasyMocap's intri/extri pair and
// a JARVIS per-camera YAML. Each must return or throw mvreid::Error, never crash, hang or throw
// anything else.

#include <cstdint>

#include "calibration/calibration_io.hpp"
#include "detection/detection_import.hpp"
#include "fuzz_input.hpp"
#include "util/error.hpp"

namespace {

// Two cameras whose images carry frame numbers 0-3, as the importers match them.
mvreid::Dataset fuzzDataset() {
  mvreid::Dataset d;
  d.folder = mvreid::fuzz::scratchDir();
  d.cameras = {"cam1", "cam2"};
  for (int i = 0; i < 4; ++i) {
    mvreid::FrameSet f;
    f.index = i;
    f.timestamp = i * 0.5;
    for (const auto& cam : d.cameras) f.images[cam] = cam + "/00000000000" + std::to_string(i) + ".jpg";
    d.framesets.push_back(f);
  }
  return d;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mvreid;
  namespace fs = std::filesystem;
  static const Dataset dataset = fuzzDataset();
  const fs::path root = fuzz::scratchDir();
  fs::create_directories(root / "openpose" / "cam1_json");
  fs::create_directories(root / "dlc");
  fs::create_directories(root / "easymocap");
  fs::create_directories(root / "jarvis");
  const auto openpose = fuzz::writeInput("openpose/cam1_json/cam1_000000000001_keypoints.json", data, size);
  const auto coco = fuzz::writeInput("coco_results.json", data, size);
  static const std::string imagesText = R"({"images": [{"id": 2, "file_name": "cam2/000000000002.jpg"}]})";
  const auto images =
      fuzz::writeInput("coco_images.json", reinterpret_cast<const uint8_t*>(imagesText.data()), imagesText.size());
  fuzz::writeInput("dlc/cam1DLC_resnet50.csv", data, size);
  fuzz::writeInput("easymocap/intri.yml", data, size);
  fuzz::writeInput("easymocap/extri.yml", data, size);
  fuzz::writeInput("jarvis/cam1.yaml", data, size);
  auto attempt = [](auto&& run) {
    try {
      run();
    } catch (const Error&) {
    }
  };
  DetectionImportOptions o;
  o.layout = KeypointLayout::Body25;
  o.format = DetectionFormat::OpenPose;
  o.input = root / "openpose";
  attempt([&] { importDetections(dataset, o); });
  o.format = DetectionFormat::Coco;
  o.layout = KeypointLayout::Coco17;
  o.input = coco;
  o.images = images;
  attempt([&] { importDetections(dataset, o); });
  o = {};
  o.format = DetectionFormat::Dlc;
  o.input = root / "dlc";
  attempt([&] { importDetections(dataset, o); });
  attempt([&] { validateRig(readRigEasyMocap(root / "easymocap"), "fuzz"); });
  attempt([&] { validateRig(readRigJarvis(root / "jarvis"), "fuzz"); });
  return 0;
}
