#include "util/opencv_io_plugin.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <mutex>
#include <vector>

#include "util/error.hpp"
#include "util/limits.hpp"
#include "util/opencv_io_abi.h"

namespace mvreid {
namespace fs = std::filesystem;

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

fs::path executableFolder() {
  std::vector<char> buf(4096);
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) return {};
  return fs::path(std::string(buf.data(), static_cast<std::size_t>(n))).parent_path();
}

std::vector<fs::path> candidates() {
  if (const char* chosen = std::getenv("MVREID_OPENCV_IO_PLUGIN"); chosen && *chosen) return {fs::path(chosen)};
  std::vector<fs::path> out;
  const fs::path exe = executableFolder();
  if (!exe.empty()) {
    out.push_back(exe / kOpenCvIoPluginName);
    out.push_back(exe / ".." / MVREID_INSTALL_LIBDIR / "mvreid" / kOpenCvIoPluginName);
  }
  out.push_back(fs::path(MVREID_OPENCV_IO_BUILD_DIR) / kOpenCvIoPluginName);
  return out;
}

template <typename F>
bool bind(void* handle, const char* symbol, F& f) {
  f = reinterpret_cast<F>(::dlsym(handle, symbol));
  return f != nullptr;
}

Plugin load() {
  Plugin p;
  std::string looked;
  for (const fs::path& file : candidates()) {
    looked += (looked.empty() ? "" : ", ") + file.string();
    std::error_code ec;
    if (!fs::exists(file, ec)) continue;
    void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = ::dlerror();
      p.problem = "OpenCV's codecs plugin " + file.string() + ", which cannot be loaded (" + (why ? why : "no reason given") + ")";
      return p;
    }
    if (!bind(handle, "mvreid_opencv_io_abi", p.abi) || !bind(handle, "mvreid_opencv_io_decode", p.decode) ||
        !bind(handle, "mvreid_opencv_io_video_open", p.videoOpen) ||
        !bind(handle, "mvreid_opencv_io_video_info", p.videoInfo) ||
        !bind(handle, "mvreid_opencv_io_video_read", p.videoRead) ||
        !bind(handle, "mvreid_opencv_io_video_close", p.videoClose)) {
      p.problem = "OpenCV's codecs plugin " + file.string() + ", which lacks the plugin's functions";
      return p;
    }
    if (p.abi() != MVREID_OPENCV_IO_ABI) {
      p.problem = "OpenCV's codecs plugin " + file.string() + ", which is of another version (interface " + std::to_string(p.abi()) +
                  ", expected " + std::to_string(MVREID_OPENCV_IO_ABI) + ")";
      return p;
    }
    return p;  // kept loaded for the life of the process
  }
  p.problem = "OpenCV's codecs plugin " + std::string(kOpenCvIoPluginName) + ", which was not found (looked for " + looked + ")";
  return p;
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

OpenCvVideo::OpenCvVideo(const fs::path& path) {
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
