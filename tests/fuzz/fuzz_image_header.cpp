// The image header checks and decoders (JPEG and PNG through libjpeg and libpng, the rest through
// OpenCV) on arbitrary bytes: an image within the limits or mvreid::Error. Images declaring more
// than a megapixel have their header checked only, to keep each execution short.

#include <cstdint>
#include <string>

#include "util/error.hpp"
#include "util/image_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mvreid;
  try {
    const ImageHeader h = readImageHeader(data, size, "fuzz.img");
    if (static_cast<long long>(h.width) * h.height > (1 << 20)) return 0;
    const cv::Mat image = decodeColourImage(data, size, "fuzz.img", ImageReadOptions{1, 1});
    if (image.type() != CV_8UC3 || image.cols != h.width || image.rows != h.height) __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
