#include "util/image_file.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid {

cv::Mat decodeColourImage(const std::vector<unsigned char>& bytes, const std::string& name, const ImageReadOptions& options) {
  if (bytes.empty()) throw Error(name, "", "", "is empty (0 bytes)");
  const bool jpeg = bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
  if (jpeg) {
    // A complete JPEG ends with the EOI marker (possibly followed by padding).
    std::size_t end = bytes.size();
    while (end > 2 && (bytes[end - 1] == 0x00 || bytes[end - 1] == 0x0A || bytes[end - 1] == 0x0D)) --end;
    if (end < 2 || bytes[end - 2] != 0xFF || bytes[end - 1] != 0xD9) throw Error(name, "", "", "JPEG data is truncated (no end marker)");
  }
  cv::Mat raw;
  try {
    raw = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    raw.release();
  }
  if (raw.empty()) throw Error(name, "", "", "cannot be decoded as an image");
  if (raw.depth() != CV_8U)
    throw Error(name, "", "", std::string("has ") + (raw.depth() == CV_16U ? "16-bit" : "non 8-bit") +
                                   " samples (expected 8-bit colour)");
  if (raw.channels() == 1 || raw.channels() == 2) {
    if (!options.allowGrey) throw Error(name, "", "", "is a grey image (expected colour)");
    cv::cvtColor(raw, raw, raw.channels() == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_BGRA2BGR);
  } else if (raw.channels() == 4) {
    cv::cvtColor(raw, raw, cv::COLOR_BGRA2BGR);
  }
  if (raw.cols < options.minWidth || raw.rows < options.minHeight)
    throw Error(name, "", "", "is " + std::to_string(raw.cols) + "x" + std::to_string(raw.rows) + " pixels, too small (at least " +
                                  std::to_string(options.minWidth) + "x" + std::to_string(options.minHeight) + ")");
  return raw;
}

cv::Mat readColourImage(const std::filesystem::path& path, const ImageReadOptions& options) {
  const std::string bytes = readFileBytes(path);
  return decodeColourImage(std::vector<unsigned char>(bytes.begin(), bytes.end()), path.string(), options);
}

}  // namespace mvreid
