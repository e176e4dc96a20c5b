#pragma once
// The serialized (ROS 1 wire) form of the two message types the bag importer reads, decoded with
// every length checked against the bytes there are: a message that declares a 4 GB image or a
// 2-billion-element matrix is an error naming the field, never an allocation, and a cut message
// is "ends inside <field>", never ROS's "Buffer Overrun". Independent of librosbag, so it is
// tested and fuzzed everywhere.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace mvreid::roswire {

struct Header {
  std::uint32_t seq = 0, sec = 0, nsec = 0;
  std::string frameId;
  double stamp() const { return sec + nsec * 1e-9; }
  bool stampIsZero() const { return sec == 0 && nsec == 0; }
};

// sensor_msgs/Image. `data` views the message bytes (valid while they are).
struct Image {
  Header header;
  std::uint32_t height = 0, width = 0;
  std::string encoding;
  bool bigEndian = false;
  std::uint32_t step = 0;
  const unsigned char* data = nullptr;
  std::size_t dataSize = 0;
};

// sensor_msgs/CameraInfo (the fields the importer uses).
struct CameraInfo {
  Header header;
  std::uint32_t height = 0, width = 0;
  std::string distortionModel;
  std::vector<double> D;
  std::array<double, 9> K{};
};

// Throw Error(where, "", field, ...) for a message that does not hold what it declares.
Image decodeImage(const unsigned char* bytes, std::size_t size, const std::string& where);
CameraInfo decodeCameraInfo(const unsigned char* bytes, std::size_t size, const std::string& where);

// The image as 8-bit BGR: bgr8/rgb8/bgra8/rgba8/mono8 and their 16-bit forms (high byte kept,
// as for 16-bit image files), width and height within the image limits, step and data
// consistent. An Error naming `where` and the field otherwise.
cv::Mat imageToBgr(const Image& image, const std::string& where);

// Walks the records of a ROS bag (format 2.0) before librosbag reads it, which trusts the lengths
// it finds: every record's header and data, every message record inside an uncompressed chunk
// and every index entry must lie inside the file (or its chunk), a chunk may declare at most
// kMaxBagChunkBytes and a message at most kMaxBagMessageBytes. An Error naming the bag, the
// record (by byte offset) and the field otherwise.
void checkBagStructure(const std::string& path);

}  // namespace mvreid::roswire
