#include "rosbag/ros_wire.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <functional>

#include "support/test_support.hpp"
#include "util/error.hpp"

using namespace mvreid;

namespace {

// Little-endian wire encoding, as ROS 1 serializes.
struct Wire {
  std::vector<unsigned char> bytes;
  Wire& u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<unsigned char>(v >> (8 * i)));
    return *this;
  }
  Wire& u8(unsigned v) {
    bytes.push_back(static_cast<unsigned char>(v));
    return *this;
  }
  Wire& str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
    return *this;
  }
  Wire& f64(double v) {
    unsigned char b[8];
    std::memcpy(b, &v, 8);
    bytes.insert(bytes.end(), b, b + 8);
    return *this;
  }
};

Wire image(const std::string& encoding, std::uint32_t w, std::uint32_t h, std::uint32_t step, std::uint32_t dataLength,
           std::size_t dataPresent, unsigned char fill = 7) {
  Wire m;
  m.u32(1).u32(1000).u32(5).str("cam").u32(h).u32(w).str(encoding).u8(0).u32(step).u32(dataLength);
  m.bytes.insert(m.bytes.end(), dataPresent, fill);
  return m;
}


}  // namespace

TEST(RosWire, DecodesImagesWithTheirEncodings) {
  const Wire m = image("mono16", 2, 1, 4, 4, 0);
  Wire w = m;
  for (unsigned char v : {0x34, 0x12, 0xFF, 0x80}) w.u8(v);  // 0x1234, 0x80FF little-endian
  const roswire::Image img = roswire::decodeImage(w.bytes.data(), w.bytes.size(), "m");
  EXPECT_EQ(img.header.sec, 1000u);
  EXPECT_EQ(img.encoding, "mono16");
  const cv::Mat bgr = roswire::imageToBgr(img, "m");
  ASSERT_EQ(bgr.type(), CV_8UC3);
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(0x12, 0x12, 0x12));  // the high byte, replicated
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 1), cv::Vec3b(0x80, 0x80, 0x80));
}

TEST(RosWire, LengthsAreCheckedBeforeUse) {
  const Wire huge = image("bgr8", 16, 12, 48, 0xFFFFFFF0u, 576);
  EXPECT_EQ(test::errorText([&] { roswire::decodeImage(huge.bytes.data(), huge.bytes.size(), "bag: message 0"); }),
            "bag: message 0: data: declares 4294967280 bytes but the message holds 576 more");
  const Wire cut = image("bgr8", 16, 12, 48, 576, 100);
  EXPECT_EQ(test::errorText([&] { roswire::decodeImage(cut.bytes.data(), cut.bytes.size(), "m"); }),
            "m: data: declares 576 bytes but the message holds 100 more");
  const Wire tooWide = image("bgr8", 20000, 1, 60000, 60000, 60000);
  EXPECT_NE(test::errorText([&] { roswire::imageToBgr(roswire::decodeImage(tooWide.bytes.data(), tooWide.bytes.size(), "m"), "m"); })
                .find("m: size: declares 20000x1 pixels, more than"),
            std::string::npos);
  const Wire shortStep = image("bgr8", 16, 12, 40, 576, 576);
  EXPECT_EQ(test::errorText([&] { roswire::imageToBgr(roswire::decodeImage(shortStep.bytes.data(), shortStep.bytes.size(), "m"), "m"); }),
            "m: step: 40 bytes per row, fewer than the 48 a 16 pixel bgr8 row needs");
  Wire info;
  info.u32(1).u32(1000).u32(0).str("cam").u32(12).u32(16).str("plumb_bob").u32(0x7FFFFFFF);
  EXPECT_EQ(test::errorText([&] { roswire::decodeCameraInfo(info.bytes.data(), info.bytes.size(), "info"); }),
            "info: D: declares 2147483647 elements but the message holds 0 more");
  const Wire empty;
  EXPECT_EQ(test::errorText([&] { roswire::decodeImage(empty.bytes.data(), 0, "m"); }),
            "m: header.seq: the message ends inside this field (it needs 4 more bytes, 0 are left)");
}

TEST(RosWire, BagStructureIsCheckedBeforeLibrosbagReadsIt) {
  const std::filesystem::path corpus = test::sourceDir() / "tests/data/malformed/rosbag";
  EXPECT_NO_THROW(roswire::checkBagStructure((corpus / "valid.bag").string()));
  EXPECT_NE(test::errorText([&] { roswire::checkBagStructure((corpus / "truncated.bag").string()); }).find("truncated bag?"),
            std::string::npos);
  test::TempDir dir;
  std::ofstream(dir / "text.bag") << "not a bag";
  EXPECT_NE(test::errorText([&] { roswire::checkBagStructure((dir / "text.bag").string()); }).find("not a ROS bag of format 2.0"),
            std::string::npos);
}
