#pragma once
// Reading images the pipeline can use: 8-bit colour, whole, at least a minimum size.
// OpenCV alone decodes a truncated JPEG without complaint (grey fill), so the file's
// structure is checked first.

#include <filesystem>

#include <opencv2/core.hpp>

namespace mvreid {

struct ImageReadOptions {
  int minWidth = 8;
  int minHeight = 8;
  bool allowGrey = false;  // grey images are converted to BGR when allowed
};

// BGR 8-bit image; throws Error naming the file and the reason (missing, empty, truncated,
// not an image, 16-bit, grey, too small).
cv::Mat readColourImage(const std::filesystem::path& path, const ImageReadOptions& options = {});

// The same checks on bytes in memory (e.g. from a bag or an archive); `name` is used in errors.
cv::Mat decodeColourImage(const std::vector<unsigned char>& bytes, const std::string& name,
                          const ImageReadOptions& options = {});

}  // namespace mvreid
