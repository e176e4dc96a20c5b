// Faces on a real recording (the Panoptic demo: frame-set 1, view 00_12, whose woman in the
// navy top faces the camera) against OpenCV's own cascade classifiers run here on the same
// pixels: the plugin's detections are OpenCV's, the profile cascade mirrored finds the faces
// turned the other way.

#include "facing/face_detector.hpp"

#include <algorithm>
#include <tuple>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "support/test_support.hpp"
#include "util/error.hpp"
#include "util/image_file.hpp"

namespace mvreid {
namespace {

// The head of p05 of the identity labels (tests/data/panoptic-identities): head top (897, 303),
// neck (898, 403); the region a head of that size takes.
cv::Mat headRegion(const std::filesystem::path& image) {
  const cv::Mat colour = readColourImage(image);
  cv::Mat grey;
  cv::cvtColor(colour(cv::Rect(807, 263, 180, 180)), grey, cv::COLOR_BGR2GRAY);
  return grey;
}

// Boxes in a fixed order (OpenCV's parallel scan returns them in any).
std::vector<cv::Rect> sorted(std::vector<cv::Rect> boxes) {
  std::sort(boxes.begin(), boxes.end(), [](const cv::Rect& a, const cv::Rect& b) {
    return std::tie(a.x, a.y, a.width, a.height) < std::tie(b.x, b.y, b.width, b.height);
  });
  return boxes;
}

std::vector<cv::Rect> opencv(const std::string& cascade, const cv::Mat& grey, int minSize, int maxSize) {
  cv::CascadeClassifier c(defaultFaceCascadeFolder() / cascade);
  std::vector<cv::Rect> boxes;
  std::vector<int> levels;
  std::vector<double> weights;
  c.detectMultiScale(grey, boxes, levels, weights, 1.1, 3, 0, cv::Size(minSize, minSize), cv::Size(maxSize, maxSize), true);
  return sorted(boxes);
}

std::vector<cv::Rect> boxesOf(const std::vector<FaceDetection>& found, FaceView view) {
  std::vector<cv::Rect> out;
  for (const FaceDetection& f : found)
    if (f.view == view) out.push_back(f.box);
  return sorted(out);
}

TEST(FaceDetector, FindsOpenCVsFacesAndTellsProfilesApart) {
  MVREID_SHARED_FILE(image, "data/panoptic-demo/00_12/00_12_00005514.jpg");
  ASSERT_TRUE(std::filesystem::exists(defaultFaceCascadeFolder() / "haarcascade_frontalface_default.xml"))
      << "OpenCV's face cascades (opencv-data) are not installed";
  const cv::Mat grey = headRegion(image);
  const FaceDetector detector;
  const std::vector<FaceDetection> found = detector.detect(grey, 30, 130);
  const std::vector<cv::Rect> frontal = boxesOf(found, FaceView::Frontal);
  // She faces the camera: a frontal face, the one OpenCV finds.
  ASSERT_FALSE(frontal.empty());
  EXPECT_EQ(frontal, opencv("haarcascade_frontalface_default.xml", grey, 30, 130));
  EXPECT_EQ(boxesOf(found, FaceView::ProfileLeft), opencv("haarcascade_profileface.xml", grey, 30, 130));
  cv::Mat flipped;
  cv::flip(grey, flipped, 1);
  std::vector<cv::Rect> right = opencv("haarcascade_profileface.xml", flipped, 30, 130);
  for (cv::Rect& r : right) r.x = grey.cols - r.x - r.width;
  right = sorted(right);
  EXPECT_EQ(boxesOf(found, FaceView::ProfileRight), right);
  // The region mirrored: its faces turned towards the image's left are the others.
  const std::vector<FaceDetection> mirrored = detector.detect(flipped, 30, 130);
  std::vector<cv::Rect> backLeft = boxesOf(mirrored, FaceView::ProfileLeft);
  for (cv::Rect& r : backLeft) r.x = grey.cols - r.x - r.width;
  backLeft = sorted(backLeft);
  EXPECT_EQ(backLeft, boxesOf(found, FaceView::ProfileRight));
  for (const FaceDetection& f : found) EXPECT_GT(f.weight, 0.0);
}

TEST(FaceDetector, AFolderWithoutCascadesNamesThePackage) {
  test::TempDir dir;
  const std::string message = test::errorText([&] { FaceDetector detector(dir.path()); });
  EXPECT_NE(message.find("haarcascade_frontalface_default.xml"), std::string::npos) << message;
  EXPECT_NE(message.find("opencv-data"), std::string::npos) << message;
}

}  // namespace
}  // namespace mvreid
