#pragma once
// Reading images the pipeline can use: 8-bit BGR, whole, of a size this program can hold.
// The header is checked before anything is decoded (format, declared size against the limits of
// util/limits.hpp). JPEG and PNG are decoded here with libjpeg and libpng directly, so that a
// truncated or corrupt file is an error (OpenCV alone decodes a cut JPEG as grey with a warning
// on stderr), with OpenCV's conversions: grey is replicated, alpha dropped, 16-bit samples keep
// their high byte (cv::imread(IMREAD_COLOR) gives the same pixels). Other formats go through
// OpenCV's codecs (util/opencv_io_plugin.hpp) after their header check. JPEG is written here too.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace mvreid {

struct ImageHeader {
  std::string format;  // "JPEG", "PNG", "BMP", "TIFF", "PNM" or "WebP"
  int width = 0, height = 0;
};

// The limits as a phrase for messages: "at most 16384 pixels a side and 8192x8192 in all".
std::string imageLimitText();

// Throws Error(name, "", "size", ...) when width x height is empty or beyond the limits.
void checkImageSize(long long width, long long height, const std::string& name);

// The format and declared size from the first bytes of an image. `whole` says whether `data`
// is the whole file: when it is not and the header runs past it, `needMore` is set (if given)
// instead of an error. An Error naming `name` for an unknown format, a damaged or cut header, or
// a size outside the limits.
ImageHeader readImageHeader(const unsigned char* data, std::size_t size, const std::string& name, bool whole = true,
                            bool* needMore = nullptr);

// The header of an image file, reading no more of it than the header needs.
ImageHeader readImageFileHeader(const std::filesystem::path& path);

struct ImageReadOptions {
  int minWidth = 8;
  int minHeight = 8;
};

// BGR 8-bit image; throws Error naming the file and the reason (missing, empty, not an image,
// too large, too small, truncated or corrupt).
cv::Mat readColourImage(const std::filesystem::path& path, const ImageReadOptions& options = {});

// The same checks on bytes in memory (e.g. from a bag or an archive); `name` is used in errors.
cv::Mat decodeColourImage(const unsigned char* data, std::size_t size, const std::string& name,
                          const ImageReadOptions& options = {});
cv::Mat decodeColourImage(const std::vector<unsigned char>& bytes, const std::string& name,
                          const ImageReadOptions& options = {});

// JPEG bytes of an 8-bit BGR or grey image at `quality` (1..100): baseline, the libjpeg defaults
// (4:2:0), as cv::imencode(".jpg", image, {IMWRITE_JPEG_QUALITY, quality}) writes them with the
// same libjpeg. `name` is used in errors.
std::string encodeJpeg(const cv::Mat& image, int quality, const std::string& name);

}  // namespace mvreid
