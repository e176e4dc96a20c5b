#include "util/opencv_io_plugin.hpp"

#include <mutex>

#include "util/error.hpp"
#include "util/limits.hpp"
#include "util/opencv_io_abi.h"
#include "util/plugin_library.hpp"

namespace mvreid {
namespace {

struct Plugin {
  int (*abi)() = nullptr;
  int (*decode)(const unsigned char*, size_t, mvreid_image_buffer, void*) = nullptr;
  void* (*videoOpen)(const char*) = nullptr;
  void (*videoInfo)(void*, double*, double*, double*, double*) = nullptr;
  int (*videoRead)(void*, mvreid_image_buffer, void*) = nullptr;
  void (*videoClose)(void*) = nullptr;
  std::string problem;  // why it could not be loaded ("" when loaded)
};

Plugin load() {
  Plugin p;
  const PluginLibrary lib =
      openPluginLibrary("OpenCV's codecs plugin", kOpenCvIoPluginName, "MVREID_OPENCV_IO_PLUGIN", MVREID_OPENCV_IO_BUILD_DIR);
  if (!lib.problem.empty()) {
    p.problem = lib.problem;
    return p;
  }
  p.problem = pluginInterfaceProblem("OpenCV's codecs plugin", lib,
                                     bindPluginFunction(lib, "mvreid_opencv_io_abi", p.abi) &&
                                     bindPluginFunction(lib, "mvreid_opencv_io_decode", p.decode) &&
                                     bindPluginFunction(lib, "mvreid_opencv_io_video_open", p.videoOpen) &&
                                     bindPluginFunction(lib, "mvreid_opencv_io_video_info", p.videoInfo) &&
                                     bindPluginFunction(lib, "mvreid_opencv_io_video_read", p.videoRead) &&
                                     bindPluginFunction(lib, "mvreid_opencv_io_video_close", p.videoClose),
                                     p.abi, MVREID_OPENCV_IO_ABI);
  return p;  // kept loaded for the life of the process
}

// Loaded once; `what` says what needed it ("a BMP image").
const Plugin& plugin(const std::string& name, const std::string& what) {
  static std::once_flag once;
  static Plugin p;
  std::call_once(once, [] { p = load(); });
  if (!p.problem.empty()) throw Error(name, "", "", what + " needs " + p.problem);
  return p;
}

unsigned char* matBuffer(void* context, int rows, int cols) {
  if (rows <= 0 || cols <= 0 || rows > kMaxImageSide || cols > kMaxImageSide ||
      static_cast<long long>(rows) * cols > kMaxImagePixels)
    return nullptr;
  auto* m = static_cast<cv::Mat*>(context);
  m->create(rows, cols, CV_8UC3);
  return m->data;
}

}  // namespace

cv::Mat decodeImageWithOpenCv(const unsigned char* data, std::size_t size, const std::string& name,
                              const std::string& format) {
  const Plugin& p = plugin(name, (format.empty() ? std::string("this image") : "a " + format + " image"));
  cv::Mat image;
  if (!p.decode(data, size, matBuffer, &image)) image.release();
  return image;
}

OpenCvVideo::OpenCvVideo(const std::filesystem::path& path) {
  const Plugin& p = plugin(path.string(), "a video");
  video_ = p.videoOpen(path.c_str());
  if (video_) p.videoInfo(video_, &width_, &height_, &frames_, &fps_);
}

OpenCvVideo::~OpenCvVideo() {
  if (video_) plugin("", "").videoClose(video_);
}

bool OpenCvVideo::read(cv::Mat& frame) {
  if (!video_) return false;
  if (plugin("", "").videoRead(video_, matBuffer, &frame)) return true;
  frame.release();
  return false;
}

}  // namespace mvreid
