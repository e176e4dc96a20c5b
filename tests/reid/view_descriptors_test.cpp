#include "reid/view_descriptors.hpp"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "util/error.hpp"

namespace mvreid {
namespace {

DescriptorOptions rg2() {
  DescriptorOptions o;
  o.kind = DescriptorKind::HistRg;
  o.histogramBins = 2;  // 2 x 2 = 4 values a joint
  return o;
}

TEST(ViewDescriptors, JointVectorsPutEachJointAtItsPlaceAndZerosElsewhere) {
  SkeletonSignature s;
  s.kind = DescriptorKind::HistRg;
  s.add(0, 1, 0, {0.1f, 0.2f, 0.3f, 0.4f});
  s.add(3, 1, 0, {1.f, 0.f, 0.f, 0.f});
  s.add(5, 2, 2, {0.f, 0.5f, 0.5f, 0.f});  // view 1 has nothing: no row for it
  std::vector<int> views;
  const Eigen::MatrixXf v = jointVectors(s, rg2(), &views);
  ASSERT_EQ(v.rows(), 2);
  ASSERT_EQ(v.cols(), 14 * 4);
  EXPECT_EQ(views, (std::vector<int>{0, 2}));
  Eigen::MatrixXf expected = Eigen::MatrixXf::Zero(2, 56);
  expected.row(0).segment(0, 4) << 0.1f, 0.2f, 0.3f, 0.4f;
  expected.row(0).segment(12, 4) << 1.f, 0.f, 0.f, 0.f;
  expected.row(1).segment(20, 4) << 0.f, 0.5f, 0.5f, 0.f;
  EXPECT_TRUE(v == expected);
  EXPECT_EQ(jointVectors(SkeletonSignature{}, rg2()).rows(), 0);
  SkeletonSignature wrong;
  wrong.add(2, 0, 0, {1.f, 2.f});
  try {
    jointVectors(wrong, rg2());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "descriptor");
  }
}

TEST(ViewDescriptors, JointMetricDescriptorRoundTripsAndIsRefusedForAnotherName) {
  DescriptorOptions o;
  o.kind = DescriptorKind::HistHsv;
  o.histogramBins = 4;
  o.keypoints.patchFraction = 0.2;
  const MetricDescriptor d = jointMetricDescriptor(o, {{"person_height", 150.0}});
  EXPECT_EQ(d.name, "joints/hist-hsv");
  EXPECT_EQ(d.length, 14 * 64);
  EXPECT_EQ(d.parameters["person_height"], 150.0);
  EXPECT_TRUE(isJointMetric(d));
  const DescriptorOptions back = jointOptionsFromMetric(d, "m.json");
  EXPECT_EQ(back.kind, DescriptorKind::HistHsv);
  EXPECT_EQ(back.histogramBins, 4);
  EXPECT_EQ(back.keypoints.patchFraction, 0.2);
  MetricDescriptor other = d;
  other.name = "joints/lbp";
  EXPECT_THROW(jointOptionsFromMetric(other, "m.json"), Error);
  other = d;
  other.length = 7;
  try {
    jointOptionsFromMetric(other, "m.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "descriptor.length");
  }
  EXPECT_FALSE(isJointMetric(stripeMetricDescriptor({})));
}

TEST(ViewDescriptors, PersonViewStripeSeesOnlyTheDescribedPixels) {
  std::mt19937 rng(2);
  cv::Mat image(300, 200, CV_8UC3);
  cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(256));
  // One joint described by an elliptic mask inside its patch.
  JointKeypoint kp;
  kp.joint = 1;
  kp.patch = cv::Rect(50, 40, 60, 160);
  kp.mask = cv::Mat(kp.patch.size(), CV_8U, cv::Scalar(0));
  cv::ellipse(kp.mask, cv::Point(30, 80), cv::Size(25, 75), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  kp.center = cv::Point2f(80, 120);
  kp.size = 60;
  PersonView view{0, image, Skeleton2D{}, std::vector<JointKeypoint>{kp}};
  const auto d = personViewStripe(view, StripeDescriptorOptions{});
  ASSERT_TRUE(d);
  // Repainting everything the keypoint does not describe changes nothing.
  PersonView repainted = view;
  repainted.image = cv::Mat(300, 200, CV_8UC3, cv::Scalar(0, 255, 0));
  image(kp.patch).copyTo(repainted.image(kp.patch), kp.mask);
  EXPECT_EQ(*personViewStripe(repainted, StripeDescriptorOptions{}), *d);
  // Too few pixels: nothing.
  EXPECT_FALSE(personViewStripe(view, StripeDescriptorOptions{}, 100000));
}

}  // namespace
}  // namespace mvreid
