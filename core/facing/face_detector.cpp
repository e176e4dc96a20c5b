#include "facing/face_detector.hpp"

#include <cstdlib>
#include <mutex>

#include "facing/opencv_faces_abi.h"
#include "util/error.hpp"
#include "util/plugin_library.hpp"

namespace mvreid {
namespace {

// OpenCV's cascade classifiers, reached through the plugin libmvreid_opencv_faces.so, loaded once.
struct Plugin {
  int (*abi)() = nullptr;
  void* (*load)(const char*, char*, size_t) = nullptr;
  void (*free)(void*) = nullptr;
  int (*detect)(void*, const unsigned char*, int, int, size_t, double, int, int, int, int*, double*, int, char*,
                size_t) = nullptr;
  std::string problem;  // why it could not be loaded ("" when loaded)
};

Plugin loadPlugin() {
  Plugin p;
  const PluginLibrary lib = openPluginLibrary("OpenCV's faces plugin", "libmvreid_opencv_faces.so",
                                              "MVREID_OPENCV_FACES_PLUGIN", MVREID_OPENCV_FACES_BUILD_DIR);
  if (!lib.problem.empty()) {
    p.problem = lib.problem;
    return p;
  }
  p.problem = pluginInterfaceProblem("OpenCV's faces plugin", lib,
                                     bindPluginFunction(lib, "mvreid_opencv_faces_abi", p.abi) &&
                                     bindPluginFunction(lib, "mvreid_opencv_faces_load", p.load) &&
                                     bindPluginFunction(lib, "mvreid_opencv_faces_free", p.free) &&
                                     bindPluginFunction(lib, "mvreid_opencv_faces_detect", p.detect),
                                     p.abi, MVREID_OPENCV_FACES_ABI);
  return p;  // kept loaded for the life of the process
}

const Plugin& plugin() {
  static std::once_flag once;
  static Plugin p;
  std::call_once(once, [] { p = loadPlugin(); });
  if (!p.problem.empty()) throw Error("", "", "", "finding faces needs " + p.problem);
  return p;
}

constexpr const char* kFrontalCascade = "haarcascade_frontalface_default.xml";
constexpr const char* kProfileCascade = "haarcascade_profileface.xml";
constexpr int kMaxFaces = 16;

}  // namespace

std::string_view faceViewName(FaceView view) {
  switch (view) {
    case FaceView::Frontal: return "frontal";
    case FaceView::ProfileLeft: return "profile_left";
    case FaceView::ProfileRight: return "profile_right";
  }
  return "";
}

std::filesystem::path defaultFaceCascadeFolder() {
  if (const char* env = std::getenv("MVREID_FACE_CASCADES"); env && *env) return env;
  return "/usr/share/opencv4/haarcascades";
}

struct FaceDetector::Impl {
  struct Cascade {
    void* handle = nullptr;
    mutable std::mutex mutex;  // OpenCV's detectMultiScale changes the classifier's state
  };
  Cascade frontal, profile;
  void (*free)(void*) = nullptr;  // set once the plugin is loaded
  ~Impl() {
    for (const Cascade* c : {&frontal, &profile})
      if (c->handle) free(c->handle);
  }
};

FaceDetector::FaceDetector(const std::filesystem::path& folder) : impl_(std::make_unique<Impl>()) {
  const Plugin& p = plugin();
  impl_->free = p.free;
  const std::filesystem::path dir = folder.empty() ? defaultFaceCascadeFolder() : folder;
  for (auto [cascade, name] : {std::pair{&impl_->frontal, kFrontalCascade}, std::pair{&impl_->profile, kProfileCascade}}) {
    const std::filesystem::path file = dir / name;
    if (!std::filesystem::exists(file))
      throw Error(file.string(), "", "", "missing: OpenCV's face cascades (Debian package opencv-data, or set MVREID_FACE_CASCADES)");
    char error[256] = "";
    cascade->handle = p.load(file.string().c_str(), error, sizeof error);
    if (!cascade->handle) throw Error(file.string(), "", "", error);
  }
}

FaceDetector::~FaceDetector() = default;

std::vector<FaceDetection> FaceDetector::detect(const cv::Mat& grey, int minSize, int maxSize) const {
  if (grey.type() != CV_8UC1) throw Error("", "", "image", "expected an 8-bit grey image");
  std::vector<FaceDetection> out;
  if (grey.empty() || minSize > grey.cols || minSize > grey.rows) return out;
  const Plugin& p = plugin();
  const auto run = [&](const Impl::Cascade& cascade, const cv::Mat& image, FaceView view, bool mirrored) {
    int boxes[4 * kMaxFaces];
    double weights[kMaxFaces];
    char error[256] = "";
    int n = 0;
    {
      const std::lock_guard lock(cascade.mutex);
      n = p.detect(cascade.handle, image.data, image.rows, image.cols, image.step, 1.1, 3, minSize, maxSize, boxes, weights,
                   kMaxFaces, error, sizeof error);
    }
    if (n < 0) throw Error("", "", "faces", error);
    for (int i = 0; i < n; ++i) {
      cv::Rect box(boxes[4 * i], boxes[4 * i + 1], boxes[4 * i + 2], boxes[4 * i + 3]);
      if (mirrored) box.x = image.cols - box.x - box.width;
      out.push_back({box, view, weights[i]});
    }
  };
  const cv::Mat image = grey.isContinuous() ? grey : grey.clone();
  run(impl_->frontal, image, FaceView::Frontal, false);
  // The profile cascade finds faces turned towards the image's left; mirrored, the others.
  run(impl_->profile, image, FaceView::ProfileLeft, false);
  cv::Mat flipped;
  cv::flip(image, flipped, 1);
  run(impl_->profile, flipped, FaceView::ProfileRight, true);
  return out;
}

}  // namespace mvreid
