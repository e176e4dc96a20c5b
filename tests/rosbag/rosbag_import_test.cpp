#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "rosbag/rosbag_import.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"

#ifdef MVREID_HAVE_ROSBAG
#include <rosbag/bag.h>

#include "rosbag/ros_messages.hpp"
#endif

namespace mvreid {
namespace {
namespace fs = std::filesystem;

TEST(RosbagImport, CameraIdsFromTopics) {
  EXPECT_EQ(cameraIdFromTopic("/cam1/image_raw"), "cam1");
  EXPECT_EQ(cameraIdFromTopic("/rig/left/image"), "rig_left");
  EXPECT_EQ(cameraIdFromTopic("/image"), "image");
  EXPECT_EQ(cameraIdFromTopic("/cam 2/image"), "cam_2");
}

#ifdef MVREID_HAVE_ROSBAG

using rosmsg::CameraInfoMessage;
using rosmsg::ImageMessage;

// Writes cam1 (bgr8) and cam2 (rgb8) at 10 Hz for 1 s, cam2 3 ms late; colour encodes the frame.
void writeBag(const fs::path& path, bool withInfo2) {
  rosbag::Bag bag;
  bag.open(path.string(), rosbag::bagmode::Write);
  for (int cam = 1; cam <= 2; ++cam) {
    const std::string ns = "/cam" + std::to_string(cam);
    CameraInfoMessage info;
    info.width = 64;
    info.height = 48;
    info.distortion_model = "plumb_bob";
    info.D = {0.01 * cam, 0.0, 0.0, 0.0, 0.0};
    info.K = {100.0 + cam, 0, 31.5, 0, 100.0 + cam, 23.5, 0, 0, 1};
    if (cam == 1 || withInfo2) bag.write(ns + "/camera_info", ros::Time(1000, 0), info);
    for (int i = 0; i < 10; ++i) {
      ImageMessage im;
      const ros::Time stamp(1000.0 + 0.1 * i + (cam == 2 ? 0.003 : 0.0));
      im.header.stamp = stamp;
      im.width = 64;
      im.height = 48;
      im.encoding = cam == 1 ? "bgr8" : "rgb8";
      im.step = 64 * 3;
      im.data.resize(static_cast<std::size_t>(im.step) * im.height);
      for (std::size_t p = 0; p < im.data.size(); p += 3) {
        // Blue = 20 i, green = 100, red = 200 in BGR terms, whatever the encoding.
        const unsigned char b = static_cast<unsigned char>(20 * i), g = 100, r = 200;
        im.data[p] = cam == 1 ? b : r;
        im.data[p + 1] = g;
        im.data[p + 2] = cam == 1 ? r : b;
      }
      bag.write(ns + "/image_raw", stamp, im);
    }
  }
  bag.close();
}

TEST(RosbagImport, WrittenBagImports) {
  ASSERT_TRUE(rosbagImportAvailable());
  test::TempDir tmp;
  writeBag(tmp / "rec.bag", true);
  RosbagImportOptions o;
  o.bag = tmp / "rec.bag";
  o.sync.tolerance = 0.01;
  o.sync.targetRate = 5.0;
  const Dataset d = importRosbag(o, tmp / "ds");
  const Dataset back = loadDataset(tmp / "ds");
  EXPECT_EQ(back.cameras, (std::vector<std::string>{"cam1", "cam2"}));
  ASSERT_EQ(back.framesets.size(), 5u);  // 10 frames at 10 Hz kept at 5 Hz
  EXPECT_NEAR(back.framesets[1].timestamp, 1000.2, 1e-6);
  const Camera& c2 = back.rig.camera("cam2");
  EXPECT_EQ(c2.width, 64);
  EXPECT_DOUBLE_EQ(c2.K(0, 0), 102.0);
  ASSERT_EQ(c2.distortion.size(), 5u);
  EXPECT_DOUBLE_EQ(c2.distortion[0], 0.02);
  // Colours survive both encodings (JPEG: within a few levels).
  for (const std::string cam : {"cam1", "cam2"}) {
    const cv::Mat im = loadDatasetImage(back, back.framesets[2], cam);  // frame 4
    const cv::Scalar mean = cv::mean(im);
    EXPECT_NEAR(mean[0], 80, 4) << cam;
    EXPECT_NEAR(mean[1], 100, 4) << cam;
    EXPECT_NEAR(mean[2], 200, 4) << cam;
  }
  // Frames not in any frame-set are not kept.
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(tmp / "ds" / "images")) files += e.is_regular_file();
  EXPECT_EQ(files, 10);
}

TEST(RosbagImport, MissingCameraInfoIsAnError) {
  test::TempDir tmp;
  writeBag(tmp / "rec.bag", false);
  RosbagImportOptions o;
  o.bag = tmp / "rec.bag";
  try {
    importRosbag(o, tmp / "ds");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("camera \"cam2\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("CameraInfo"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(tmp / "ds"));
  o.imageTopics = {"/cam9/image_raw"};
  EXPECT_THROW(importRosbag(o, tmp / "ds"), Error);
  o.bag = tmp / "none.bag";
  EXPECT_THROW(importRosbag(o, tmp / "ds"), Error);
}

#endif

}  // namespace
}  // namespace mvreid
