#pragma once
// Faces in an image region, found with OpenCV's cascade classifiers (Debian ships them in
// opencv-data: /usr/share/opencv4/haarcascades): the frontal face cascade, and the profile face
// cascade on the region as it is and mirrored, which tells a face turned towards the image's left
// from one turned towards its right. opencv_objdetect is reached through the plugin
// libmvreid_opencv_faces.so (facing/opencv_faces_abi.h), loaded when a detector is made.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

namespace mvreid {

enum class FaceView {
  Frontal,       // the face towards the camera
  ProfileLeft,   // turned towards the image's left (the nose on the left of the face)
  ProfileRight,  // turned towards the image's right
};

// "frontal" | "profile_left" | "profile_right".
std::string_view faceViewName(FaceView view);

struct FaceDetection {
  cv::Rect box;       // in the image given to detect()
  FaceView view = FaceView::Frontal;
  double weight = 0;  // the cascade's level weight: how far past its last stage (higher, surer)
};

// The folder of the cascades: $MVREID_FACE_CASCADES when set, else Debian's.
std::filesystem::path defaultFaceCascadeFolder();

class FaceDetector {
public:
  // Loads haarcascade_frontalface_default.xml and haarcascade_profileface.xml from `folder`
  // (empty: defaultFaceCascadeFolder()). Throws Error naming the plugin or the file when either
  // cannot be loaded (the message says which package provides them).
  explicit FaceDetector(const std::filesystem::path& folder = {});
  ~FaceDetector();
  FaceDetector(const FaceDetector&) = delete;
  FaceDetector& operator=(const FaceDetector&) = delete;

  // The faces of `grey` (8-bit, one channel) between minSize and maxSize pixels wide. Safe to
  // call from several threads (calls to one cascade take turns).
  std::vector<FaceDetection> detect(const cv::Mat& grey, int minSize, int maxSize) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mvreid
