// Descriptors on masked keypoints: what lies outside a keypoint's mask never reaches its descriptor.

#include "features/descriptor.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace mvreid {
namespace {

struct MaskedScene {
  cv::Mat image, changed;  // `changed`: the same person on another background
  std::vector<JointKeypoint> keypoints;
};

MaskedScene maskedScene() {
  MaskedScene s;
  s.image = cv::Mat(200, 200, CV_8UC3);
  cv::randu(s.image, cv::Scalar::all(0), cv::Scalar::all(256));  // a textured background
  cv::Mat body = cv::Mat::zeros(s.image.size(), CV_8U);
  cv::ellipse(body, cv::Point(100, 100), cv::Size(30, 70), 0, 0, 360, 255, cv::FILLED);
  cv::Mat person(s.image.size(), CV_8UC3, cv::Scalar(40, 90, 200));
  cv::line(person, cv::Point(70, 80), cv::Point(130, 120), cv::Scalar(200, 200, 30), 6);  // a stripe on the clothes
  person.copyTo(s.image, body);
  s.changed = s.image.clone();
  cv::Mat other(s.image.size(), CV_8UC3);
  cv::randu(other, cv::Scalar::all(0), cv::Scalar::all(256));
  other.copyTo(s.changed, ~body);
  for (int j = 0; j < 3; ++j) {
    JointKeypoint kp;
    kp.joint = j;
    kp.center = cv::Point2f(100.f, 60.f + 40.f * j);
    kp.size = 48.f;
    kp.patch = cv::Rect(76, 36 + 40 * j, 48, 48);
    kp.mask = body(kp.patch).clone();
    s.keypoints.push_back(kp);
  }
  return s;
}

TEST(MaskedDescriptors, BackgroundOutsideTheMaskChangesNoDescriptor) {
  const MaskedScene s = maskedScene();
  for (DescriptorKind kind : allDescriptors()) {
    DescriptorOptions o;
    o.kind = kind;
    const auto a = describeKeypoints(s.image, s.keypoints, o), b = describeKeypoints(s.changed, s.keypoints, o);
    ASSERT_EQ(a.size(), 3u) << descriptorName(kind);
    ASSERT_EQ(b.size(), 3u) << descriptorName(kind);
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].values, b[i].values) << descriptorName(kind) << " keypoint " << i;
    // Without the masks the background does change them.
    std::vector<JointKeypoint> plain = s.keypoints;
    for (JointKeypoint& kp : plain) kp.mask.release();
    EXPECT_NE(describeKeypoints(s.image, plain, o)[0].values, describeKeypoints(s.changed, plain, o)[0].values)
        << descriptorName(kind);
  }
}

TEST(MaskedDescriptors, FillUsesTheMeanOfTheMaskedPixels) {
  cv::Mat image(20, 20, CV_8UC3, cv::Scalar(0, 0, 0));
  image(cv::Rect(0, 0, 10, 20)).setTo(cv::Scalar(100, 50, 20));
  JointKeypoint kp;
  kp.patch = cv::Rect(0, 0, 20, 20);
  kp.mask = cv::Mat::zeros(20, 20, CV_8U);
  kp.mask(cv::Rect(0, 0, 10, 20)).setTo(255);
  const cv::Mat filled = withUnmaskedPixelsFilled(image, {kp});
  EXPECT_EQ(filled.at<cv::Vec3b>(5, 15), cv::Vec3b(100, 50, 20));
  EXPECT_EQ(filled.at<cv::Vec3b>(5, 5), cv::Vec3b(100, 50, 20));
  // No mask: the image itself.
  kp.mask.release();
  EXPECT_EQ(withUnmaskedPixelsFilled(image, {kp}).data, image.data);
}

}  // namespace
}  // namespace mvreid
