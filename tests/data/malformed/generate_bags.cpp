// Writes the ROS bags of the malformed corpus (run once by hand; the outputs are committed):
//   g++ -std=c++20 generate_bags.cpp -o /tmp/genbags -I../../../core -I/usr/include/pluginlib \
//     -I/usr/include/class_loader -I/usr/include/rcpputils -I/usr/include/rcutils \
//     -I/usr/include/ament_index_cpp -lrosbag -lrosbag_storage -lroscpp_serialization -lrostime \
//     -lcpp_common -lconsole_bridge -lboost_filesystem && /tmp/genbags rosbag
// A small valid bag (two cameras, CameraInfo, four frames each) and copies with one length
// field changed, as a hostile or damaged file would carry them.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include <rosbag/bag.h>

#include "rosbag/ros_messages.hpp"

namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeAll(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

void put32(std::string& bytes, std::size_t at, std::uint32_t v) { std::memcpy(bytes.data() + at, &v, 4); }

std::uint32_t get32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mvreid::rosmsg;
  const std::string dir = argc > 1 ? argv[1] : ".";
  const std::string valid = dir + "/valid.bag";
  {
    rosbag::Bag bag;
    bag.open(valid, rosbag::bagmode::Write);
    for (int cam = 1; cam <= 2; ++cam) {
      const std::string ns = "/cam" + std::to_string(cam);
      CameraInfoMessage info;
      info.width = 16;
      info.height = 12;
      info.distortion_model = "plumb_bob";
      info.D = {0.0, 0.0, 0.0, 0.0, 0.0};
      info.K = {20.0, 0, 7.5, 0, 20.0, 5.5, 0, 0, 1};
      bag.write(ns + "/camera_info", ros::Time(1000, 0), info);
      for (int i = 0; i < 4; ++i) {
        ImageMessage im;
        const ros::Time stamp(1000.0 + 0.5 * i);
        im.header.stamp = stamp;
        im.width = 16;
        im.height = 12;
        im.encoding = "bgr8";
        im.step = 16 * 3;
        im.data.assign(static_cast<std::size_t>(im.step) * im.height, static_cast<unsigned char>(40 * i + cam));
        bag.write(ns + "/image_raw", stamp, im);
      }
    }
    bag.close();
  }
  const std::string bytes = readAll(valid);
  // The first image message: its encoding string "bgr8", then is_bigendian (1), step (4), data length (4).
  const std::size_t encoding = bytes.find(std::string("\x04\0\0\0bgr8", 8)) + 4;
  const std::size_t dataLength = encoding + 4 + 1 + 4;
  {
    std::string b = bytes;
    put32(b, dataLength, 0xFFFFFFF0u);  // an image of 4 GB
    writeAll(dir + "/image_declares_4GB.bag", b);
  }
  {
    std::string b = bytes;
    put32(b, dataLength, get32(b, dataLength) + 100);  // 100 bytes more than the message holds
    writeAll(dir + "/image_data_cut.bag", b);
  }
  {
    // The first CameraInfo: the distortion model as serialized (length 9, "plumb_bob"; the bare
    // word also appears in the message definition), then the length of D.
    std::string b = bytes;
    put32(b, b.find(std::string("\x09\0\0\0plumb_bob", 13)) + 13, 0x7FFFFFFFu);  // two billion coefficients
    writeAll(dir + "/camera_info_2G_coefficients.bag", b);
  }
  {
    // The bag header's index_pos one byte into the first connection record, whose bytes librosbag
    // would then take for lengths.
    std::string b = bytes;
    const std::size_t at = b.find("index_pos=") + 10;
    put32(b, at, get32(b, at) + 1);
    writeAll(dir + "/index_pos_inside_record.bag", b);
  }
  writeAll(dir + "/truncated.bag", bytes.substr(0, bytes.size() / 2));
  return 0;
}
