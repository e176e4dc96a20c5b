#pragma once
// The C interface of the OpenCV faces plugin (libmvreid_opencv_faces.so, core/facing/plugin/):
// OpenCV's cascade classifiers (opencv_objdetect), which find frontal and profile faces in the
// head region of a person for the evidence of which way the person faces. opencv_objdetect and
// the libraries behind it are loaded only when faces are first looked for, not at every start of
// the program. Plain C types only; no C++ exception crosses it.

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

// Raised whenever a function or its meaning changes; the loader refuses another version.
#define MVREID_OPENCV_FACES_ABI 1

int mvreid_opencv_faces_abi(void);

// Reads a cascade classifier (OpenCV's XML format, e.g. haarcascade_frontalface_default.xml):
// a handle, or NULL with the reason in `error` (at most error_size bytes, terminated).
void* mvreid_opencv_faces_load(const char* path, char* error, size_t error_size);
void mvreid_opencv_faces_free(void* cascade);

// cv::CascadeClassifier::detectMultiScale3 (with the rejection levels) on an 8-bit grey image
// (rows x cols, `step` bytes a row), faces between min_size and max_size pixels: at most
// max_faces detections, each x, y, width, height into `boxes` (4 ints) and its level weight into
// `weights`. The number found (at most max_faces), or -1 with the reason in `error`. One call at
// a time per cascade.
int mvreid_opencv_faces_detect(void* cascade, const unsigned char* grey, int rows, int cols, size_t step,
                               double scale_factor, int min_neighbours, int min_size, int max_size, int* boxes,
                               double* weights, int max_faces, char* error, size_t error_size);

#ifdef __cplusplus
}
#endif
