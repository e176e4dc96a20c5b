#pragma once
// The C interface of the OpenCV codecs plugin (libmvreid_opencv_io.so, util/plugin/): image
// formats other than JPEG and PNG, and video. OpenCV's imgcodecs and videoio pull in some two
// hundred shared libraries (GDAL, GDCM, OpenEXR, GStreamer, FFmpeg) whose loading took most of
// the program's start-up; in a plugin they are loaded only when such a file is read.
// Plain C types only, so that the loader and the plugin need agree on nothing else; no C++
// exception crosses it.

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

// Raised whenever a function or its meaning changes; the loader refuses another version.
#define MVREID_OPENCV_IO_ABI 1

// Gives the plugin somewhere to put a rows x cols 8-bit BGR image: rows * cols * 3 bytes,
// rows contiguous. NULL refuses the image.
typedef unsigned char* (*mvreid_image_buffer)(void* context, int rows, int cols);

int mvreid_opencv_io_abi(void);

// Decodes image bytes (cv::imdecode, IMREAD_COLOR | IMREAD_IGNORE_ORIENTATION). 1 when an image
// was decoded and copied into the buffer, 0 when OpenCV could not decode it.
int mvreid_opencv_io_decode(const unsigned char* data, size_t size, mvreid_image_buffer buffer, void* context);

// A video opened with FFmpeg, or NULL (cannot be opened).
void* mvreid_opencv_io_video_open(const char* path);
// Width, height, frame count (as its index lists it) and frame rate, as OpenCV reports them.
void mvreid_opencv_io_video_info(void* video, double* width, double* height, double* frames, double* fps);
// The next frame: 1 when one was decoded into the buffer, 0 at the end or when none decodes.
int mvreid_opencv_io_video_read(void* video, mvreid_image_buffer buffer, void* context);
void mvreid_opencv_io_video_close(void* video);

#ifdef __cplusplus
}
#endif
