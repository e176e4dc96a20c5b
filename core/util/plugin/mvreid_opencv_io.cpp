// libmvreid_opencv_io.so: OpenCV's image codecs and video behind the C interface of
// util/opencv_io_abi.h, loaded by util/opencv_io.cpp on first use.

#include <cstring>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "util/opencv_io_abi.h"

namespace {

int copyOut(const cv::Mat& image, mvreid_image_buffer buffer, void* context) {
  if (image.empty() || image.type() != CV_8UC3) return 0;
  unsigned char* out = buffer(context, image.rows, image.cols);
  if (!out) return 0;
  const std::size_t row = static_cast<std::size_t>(image.cols) * 3;
  for (int y = 0; y < image.rows; ++y) std::memcpy(out + row * static_cast<std::size_t>(y), image.ptr(y), row);
  return 1;
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int mvreid_opencv_io_abi(void) { return MVREID_OPENCV_IO_ABI; }

__attribute__((visibility("default"))) int mvreid_opencv_io_decode(const unsigned char* data, size_t size,
                                                                  mvreid_image_buffer buffer, void* context) {
  try {
    const cv::Mat bytes(1, static_cast<int>(size), CV_8U, const_cast<unsigned char*>(data));
    return copyOut(cv::imdecode(bytes, cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION), buffer, context);
  } catch (...) {
    return 0;
  }
}

__attribute__((visibility("default"))) void* mvreid_opencv_io_video_open(const char* path) {
  try {
    auto* capture = new cv::VideoCapture(path, cv::CAP_FFMPEG);
    if (capture->isOpened()) return capture;
    delete capture;
  } catch (...) {
  }
  return nullptr;
}

__attribute__((visibility("default"))) void mvreid_opencv_io_video_info(void* video, double* width, double* height,
                                                                       double* frames, double* fps) {
  auto* capture = static_cast<cv::VideoCapture*>(video);
  try {
    *width = capture->get(cv::CAP_PROP_FRAME_WIDTH);
    *height = capture->get(cv::CAP_PROP_FRAME_HEIGHT);
    *frames = capture->get(cv::CAP_PROP_FRAME_COUNT);
    *fps = capture->get(cv::CAP_PROP_FPS);
  } catch (...) {
    *width = *height = *frames = *fps = 0;
  }
}

__attribute__((visibility("default"))) int mvreid_opencv_io_video_read(void* video, mvreid_image_buffer buffer,
                                                                      void* context) {
  try {
    cv::Mat frame;
    if (!static_cast<cv::VideoCapture*>(video)->read(frame)) return 0;
    return copyOut(frame, buffer, context);
  } catch (...) {
    return 0;
  }
}

__attribute__((visibility("default"))) void mvreid_opencv_io_video_close(void* video) {
  delete static_cast<cv::VideoCapture*>(video);
}

}  // extern "C"
