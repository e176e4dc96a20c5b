#pragma once
// OpenCV's image codecs (formats other than JPEG and PNG) and video decoding, reached through
// the plugin libmvreid_opencv_io.so (util/opencv_io_abi.h), loaded on first use so that a
// program that reads only JPEG and PNG never loads the two hundred libraries behind them.
// The plugin is looked for in the file named by MVREID_OPENCV_IO_PLUGIN if that is set, else
// beside the executable, in the installed library folder (../<libdir>/mvreid from the
// executable's folder, /usr/lib/mvreid for the package) and in the build tree. A plugin that
// cannot be loaded is an Error naming the file being read and the plugin.

#include <cstddef>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace mvreid {

// The plugin's file name.
inline constexpr const char* kOpenCvIoPluginName = "libmvreid_opencv_io.so";

// Image bytes decoded by OpenCV (8-bit BGR), or an empty image when OpenCV cannot decode them.
// `name` is the file the bytes came from and `format` theirs ("BMP"), named by the error when
// the plugin is missing: "x.bmp: a BMP image needs OpenCV's codecs plugin ..., which was not found".
cv::Mat decodeImageWithOpenCv(const unsigned char* data, std::size_t size, const std::string& name,
                              const std::string& format);

// A video file decoded by OpenCV's FFmpeg back end, frame by frame.
class OpenCvVideo {
public:
  // Throws Error naming `path` when the plugin cannot be loaded; isOpened() says whether the
  // file could be opened as a video.
  explicit OpenCvVideo(const std::filesystem::path& path);
  ~OpenCvVideo();
  OpenCvVideo(const OpenCvVideo&) = delete;
  OpenCvVideo& operator=(const OpenCvVideo&) = delete;

  bool isOpened() const { return video_ != nullptr; }
  // As the file declares them (0 when it does not).
  double width() const { return width_; }
  double height() const { return height_; }
  double frameCount() const { return frames_; }
  double fps() const { return fps_; }
  // The next frame (8-bit BGR); false at the end or when no further frame decodes.
  bool read(cv::Mat& frame);

private:
  void* video_ = nullptr;
  double width_ = 0, height_ = 0, frames_ = 0, fps_ = 0;
};

}  // namespace mvreid
