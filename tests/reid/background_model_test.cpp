// The empty scene from a recording's frames (per-pixel median, people left out) and the foreground.

#include "reid/background_model.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "util/error.hpp"

namespace mvreid {
namespace {

TEST(MedianImage, PerPixelAndChannelMedian) {
  std::vector<cv::Mat> images;
  const int values[5] = {9, 1, 7, 3, 200};
  for (int v : values) images.emplace_back(2, 3, CV_8UC3, cv::Scalar(v, 255 - v, v / 2));
  const cv::Mat m = medianImage(images);
  EXPECT_EQ(m.at<cv::Vec3b>(1, 2), cv::Vec3b(7, 255 - 7, 3));  // medians of {9,1,7,3,200}, {246,...}, {4,0,3,1,100}
  // Even count: the lower middle value.
  images.pop_back();
  EXPECT_EQ(medianImage(images).at<cv::Vec3b>(0, 0)[0], 3);
}

TEST(MedianImage, ExcludedPixelsLeaveTheMedian) {
  // A person (value 30) stands on the same pixel in three of five frames: the plain median takes
  // the person, the median without the person's pixels the floor (value 200).
  std::vector<cv::Mat> images, exclude;
  for (int i = 0; i < 5; ++i) {
    cv::Mat im(4, 4, CV_8UC3, cv::Scalar::all(200 + i));
    cv::Mat mask = cv::Mat::zeros(4, 4, CV_8U);
    if (i < 3) {
      im.at<cv::Vec3b>(1, 1) = cv::Vec3b(30, 30, 30);
      mask.at<uchar>(1, 1) = 255;
    }
    images.push_back(im);
    exclude.push_back(mask);
  }
  EXPECT_EQ(medianImage(images).at<cv::Vec3b>(1, 1)[0], 30);
  EXPECT_EQ(medianImage(images, exclude).at<cv::Vec3b>(1, 1)[0], 203);  // median of {203, 204}: the lower
  EXPECT_EQ(medianImage(images, exclude).at<cv::Vec3b>(0, 0)[0], 202);  // untouched pixels: all five
  // Excluded everywhere: every image counts again.
  for (cv::Mat& m : exclude) m.at<uchar>(2, 2) = 255;
  EXPECT_EQ(medianImage(images, exclude).at<cv::Vec3b>(2, 2)[0], 202);
}

TEST(MedianImage, RefusesMixedInput) {
  EXPECT_THROW(medianImage({}), Error);
  EXPECT_THROW(medianImage({cv::Mat(2, 2, CV_8UC3), cv::Mat(2, 3, CV_8UC3)}), Error);
  EXPECT_THROW(medianImage({cv::Mat(2, 2, CV_8UC1)}), Error);
  EXPECT_THROW(medianImage({cv::Mat(2, 2, CV_8UC3)}, {cv::Mat(3, 3, CV_8UC1)}), Error);
}

TEST(ForegroundMask, ThePersonAndNotTheNoise) {
  cv::Mat background(120, 160, CV_8UC3, cv::Scalar(180, 185, 190));
  cv::Mat noise(background.size(), CV_8UC3);
  cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(9));  // +-4 per channel: JPEG-like
  cv::Mat image = background + noise;
  cv::rectangle(image, cv::Rect(60, 20, 30, 80), cv::Scalar(40, 40, 60), cv::FILLED);  // dark clothes
  const cv::Mat fg = foregroundMask(image, background);
  EXPECT_EQ(cv::countNonZero(fg(cv::Rect(63, 23, 24, 74))), 24 * 74);  // inside the person
  EXPECT_EQ(cv::countNonZero(fg(cv::Rect(0, 0, 50, 120))), 0);         // the empty scene
  // The mask hugs the person within the 5 x 5 averaging.
  EXPECT_LE(cv::countNonZero(fg), (30 + 4) * (80 + 4));
  ForegroundOptions high;
  high.threshold = 500;
  EXPECT_EQ(cv::countNonZero(foregroundMask(image, background, high)), 0);
}

}  // namespace
}  // namespace mvreid
