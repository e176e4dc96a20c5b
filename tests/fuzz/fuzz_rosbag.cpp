// The ROS bag importer on arbitrary bytes: the message decoders alone, then the whole import
// (structure check, librosbag, decoding, staging) of the bytes as a bag file. A dataset or
// mvreid::Error, never a crash, an allocation beyond the limits or another exception.

#include <cstdint>
#include <string>

#include "rosbag/rosbag_import.hpp"
#include "rosbag/ros_wire.hpp"
#include "fuzz_input.hpp"
#include "util/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mvreid;
  try {
    const roswire::Image image = roswire::decodeImage(data, size, "image");
    (void)roswire::imageToBgr(image, "image");
  } catch (const Error&) {
  }
  try {
    (void)roswire::decodeCameraInfo(data, size, "camera_info");
  } catch (const Error&) {
  }
  if (!rosbagImportAvailable()) return 0;
  RosbagImportOptions options;
  options.bag = fuzz::writeInput("input.bag", data, size);
  try {
    (void)importRosbag(options, fuzz::scratchDir() / "dataset");
  } catch (const Error&) {
  }
  return 0;
}
