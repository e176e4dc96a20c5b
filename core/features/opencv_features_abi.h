#pragma once
// The C interface of the OpenCV features plugin (libmvreid_opencv_features.so,
// features/plugin/): OpenCV's SIFT descriptor. opencv_features2d and the opencv_flann behind
// it cost every start of the program about 1.5 ms of CPU; in a plugin they are loaded only when
// SIFT descriptors are computed. Plain C types only; no C++ exception crosses it.

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

// Raised whenever a function or its meaning changes; the loader refuses another version.
#define MVREID_OPENCV_FEATURES_ABI 1

int mvreid_opencv_features_abi(void);

// cv::SIFT::compute on an 8-bit grey image (rows x cols, `step` bytes a row) at `count`
// keypoints, each x, y and size (octave 0, angle 0): 128 floats a keypoint into `out`, in the
// keypoints' order. 1, or 0 with the reason in `error` (at most error_size bytes, terminated).
int mvreid_opencv_features_sift(const unsigned char* grey, int rows, int cols, size_t step, const float* keypoints,
                                int count, float* out, char* error, size_t error_size);

#ifdef __cplusplus
}
#endif
