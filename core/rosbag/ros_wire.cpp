#include "rosbag/ros_wire.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include <opencv2/imgproc.hpp>

#include "util/error.hpp"
#include "util/file_io.hpp"
#include "util/image_file.hpp"
#include "util/limits.hpp"

namespace mvreid::roswire {

namespace {

class Reader {
public:
  Reader(const unsigned char* bytes, std::size_t size, const std::string& where) : p_(bytes), left_(size), where_(where) {}

  const unsigned char* take(std::size_t n, const char* field) {
    if (n > left_)
      throw Error(where_, "", field, "the message ends inside this field (it needs " + std::to_string(n) + " more bytes, " +
                                         std::to_string(left_) + " are left)");
    const unsigned char* at = p_;
    p_ += n;
    left_ -= n;
    return at;
  }
  std::uint32_t u32(const char* field) {
    const unsigned char* b = take(4, field);
    return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 | static_cast<std::uint32_t>(b[2]) << 16 |
           static_cast<std::uint32_t>(b[3]) << 24;
  }
  std::uint8_t u8(const char* field) { return *take(1, field); }
  double f64(const char* field) {
    double v;
    std::memcpy(&v, take(8, field), 8);
    return v;
  }
  // A length-prefixed run of `element`-byte items, checked against what is left before use.
  std::size_t count(std::size_t element, const char* field) {
    const std::uint32_t n = u32(field);
    if (static_cast<std::uint64_t>(n) * element > left_)
      throw Error(where_, "", field, "declares " + std::to_string(n) + (element == 1 ? " bytes" : " elements") +
                                         " but the message holds " + std::to_string(left_ / element) + " more");
    return n;
  }
  std::string string(const char* field) {
    const std::size_t n = count(1, field);
    const unsigned char* b = take(n, field);
    return std::string(reinterpret_cast<const char*>(b), n);
  }
  Header header() {
    Header h;
    h.seq = u32("header.seq");
    h.sec = u32("header.stamp");
    h.nsec = u32("header.stamp");
    h.frameId = string("header.frame_id");
    return h;
  }

private:
  const unsigned char* p_;
  std::size_t left_;
  const std::string& where_;
};

}  // namespace

Image decodeImage(const unsigned char* bytes, std::size_t size, const std::string& where) {
  Reader r(bytes, size, where);
  Image m;
  m.header = r.header();
  m.height = r.u32("height");
  m.width = r.u32("width");
  m.encoding = r.string("encoding");
  m.bigEndian = r.u8("is_bigendian") != 0;
  m.step = r.u32("step");
  m.dataSize = r.count(1, "data");
  m.data = r.take(m.dataSize, "data");
  return m;
}

CameraInfo decodeCameraInfo(const unsigned char* bytes, std::size_t size, const std::string& where) {
  Reader r(bytes, size, where);
  CameraInfo m;
  m.header = r.header();
  m.height = r.u32("height");
  m.width = r.u32("width");
  m.distortionModel = r.string("distortion_model");
  const std::size_t n = r.count(8, "D");
  for (std::size_t i = 0; i < n; ++i) m.D.push_back(r.f64("D"));
  for (double& k : m.K) k = r.f64("K");
  for (int i = 0; i < 9 + 12; ++i) r.f64(i < 9 ? "R" : "P");
  r.u32("binning_x");
  r.u32("binning_y");
  for (const char* f : {"roi.x_offset", "roi.y_offset", "roi.height", "roi.width"}) r.u32(f);
  r.u8("roi.do_rectify");
  for (double v : m.D)
    if (!std::isfinite(v)) throw Error(where, "", "D", "holds a value that is not finite");
  for (double v : m.K)
    if (!std::isfinite(v)) throw Error(where, "", "K", "holds a value that is not finite");
  return m;
}

cv::Mat imageToBgr(const Image& m, const std::string& where) {
  const std::string& enc = m.encoding;
  int channels = 0, code = -1;
  bool deep = false;
  const auto is = [&](const char* a, const char* b) { return enc == a || enc == b; };
  if (is("bgr8", "8UC3")) {
    channels = 3;
  } else if (is("rgb8", "rgb8")) {
    channels = 3, code = cv::COLOR_RGB2BGR;
  } else if (is("bgra8", "8UC4")) {
    channels = 4, code = cv::COLOR_BGRA2BGR;
  } else if (is("rgba8", "rgba8")) {
    channels = 4, code = cv::COLOR_RGBA2BGR;
  } else if (is("mono8", "8UC1")) {
    channels = 1, code = cv::COLOR_GRAY2BGR;
  } else if (is("bgr16", "16UC3")) {
    channels = 3, deep = true;
  } else if (is("rgb16", "rgb16")) {
    channels = 3, deep = true, code = cv::COLOR_RGB2BGR;
  } else if (is("bgra16", "16UC4")) {
    channels = 4, deep = true, code = cv::COLOR_BGRA2BGR;
  } else if (is("rgba16", "rgba16")) {
    channels = 4, deep = true, code = cv::COLOR_RGBA2BGR;
  } else if (is("mono16", "16UC1")) {
    channels = 1, deep = true, code = cv::COLOR_GRAY2BGR;
  } else {
    throw Error(where, "", "encoding",
                "unsupported image encoding \"" + enc + "\" (bgr8, rgb8, bgra8, rgba8, mono8 and their 16-bit forms)");
  }
  checkImageSize(m.width, m.height, where);
  const std::size_t sample = deep ? 2 : 1;
  const std::size_t rowBytes = static_cast<std::size_t>(m.width) * channels * sample;
  if (m.step < rowBytes)
    throw Error(where, "", "step", std::to_string(m.step) + " bytes per row, fewer than the " + std::to_string(rowBytes) +
                                       " a " + std::to_string(m.width) + " pixel " + enc + " row needs");
  if (m.dataSize < static_cast<std::size_t>(m.step) * m.height)
    throw Error(where, "", "data", "holds " + std::to_string(m.dataSize) + " bytes, fewer than step x height = " +
                                       std::to_string(static_cast<std::size_t>(m.step) * m.height));
  // 8-bit samples: the high byte of each 16-bit one (what reading a 16-bit image file gives).
  cv::Mat eight(static_cast<int>(m.height), static_cast<int>(m.width), CV_8UC(channels));
  for (std::uint32_t y = 0; y < m.height; ++y) {
    const unsigned char* src = m.data + static_cast<std::size_t>(y) * m.step;
    unsigned char* dst = eight.ptr(static_cast<int>(y));
    if (!deep) {
      std::memcpy(dst, src, rowBytes);
    } else {
      const std::size_t high = m.bigEndian ? 0 : 1;
      for (std::size_t i = 0; i < rowBytes / 2; ++i) dst[i] = src[2 * i + high];
    }
  }
  if (code < 0) return eight;
  cv::Mat out;
  cv::cvtColor(eight, out, code);
  return out;
}

}  // namespace mvreid::roswire

namespace mvreid::roswire {

namespace {

// Record header fields: [u32 length]["name=value"]...
std::map<std::string, std::string> headerFields(const std::string& bytes, const std::string& where) {
  std::map<std::string, std::string> fields;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    if (bytes.size() - pos < 4) throw Error(where, "", "header", "a field length is cut");
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + pos, 4);
    pos += 4;
    if (n > bytes.size() - pos) throw Error(where, "", "header", "a field of " + std::to_string(n) + " bytes runs past the header");
    const std::string field = bytes.substr(pos, n);
    pos += n;
    const std::size_t eq = field.find('=');
    if (eq == std::string::npos) throw Error(where, "", "header", "a field without \"=\"");
    fields[field.substr(0, eq)] = field.substr(eq + 1);
  }
  return fields;
}

// A binary field of the record header (little-endian, as the bag stores it).
template <typename T>
T binaryField(const std::map<std::string, std::string>& fields, const char* name, const std::string& where) {
  const auto it = fields.find(name);
  if (it == fields.end() || it->second.size() != sizeof(T))
    throw Error(where, "", name, "missing or not " + std::to_string(sizeof(T)) + " bytes");
  T v = 0;
  std::memcpy(&v, it->second.data(), sizeof(T));
  return v;
}

class BagFile {
public:
  explicit BagFile(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw Error(path, "", "", "cannot open the bag");
    in_.seekg(0, std::ios::end);
    size_ = static_cast<std::uint64_t>(in_.tellg());
  }
  std::uint64_t size() const { return size_; }
  std::string read(std::uint64_t at, std::uint64_t n, const std::string& where, const char* field) {
    if (at > size_ || n > size_ - at) throw Error(where, "", field, "runs past the end of the file (truncated bag?)");
    std::string bytes(static_cast<std::size_t>(n), '\0');
    in_.seekg(static_cast<std::streamoff>(at));
    if (!in_.read(bytes.data(), static_cast<std::streamsize>(n))) throw Error(where, "", field, "cannot be read");
    return bytes;
  }
  std::uint32_t u32(std::uint64_t at, const std::string& where, const char* field) {
    const std::string b = read(at, 4, where, field);
    std::uint32_t v = 0;
    std::memcpy(&v, b.data(), 4);
    return v;
  }

private:
  std::string path_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
};

constexpr std::uint32_t kMaxRecordHeaderBytes = 1u << 20;

bool isConnection(const std::map<std::string, std::string>& fields) {
  const auto op = fields.find("op");
  return op != fields.end() && op->second.size() == 1 && op->second[0] == 0x07;
}

}  // namespace

void checkBagStructure(const std::string& path) {
  BagFile bag(path);
  const std::string magic = "#ROSBAG V2.0\n";
  if (bag.size() < magic.size() || bag.read(0, magic.size(), path, "version") != magic)
    throw Error(path, "", "", "not a ROS bag of format 2.0 (no \"#ROSBAG V2.0\" line)");
  std::uint64_t pos = magic.size();
  std::uint32_t lastChunkSize = 0;
  bool lastChunkOpen = false;
  std::set<std::uint64_t> chunks;
  std::vector<std::pair<std::uint64_t, std::string>> chunkRefs;
  std::set<std::uint64_t> records;                                  // where each record starts
  std::optional<std::pair<std::uint64_t, std::string>> indexRef;  // the bag header's index_pos
  while (pos < bag.size()) {
    const std::string where = path + ": record at byte " + std::to_string(pos);
    const std::uint32_t headerLength = bag.u32(pos, where, "header length");
    if (headerLength > kMaxRecordHeaderBytes)
      throw Error(where, "", "header length", "declares " + std::to_string(headerLength) + " bytes");
    const auto fields = headerFields(bag.read(pos + 4, headerLength, where, "header"), where);
    const std::uint64_t dataAt = pos + 4 + headerLength;
    const std::uint32_t dataLength = bag.u32(dataAt, where, "data length");
    if (dataLength > bag.size() - dataAt - 4)
      throw Error(where, "", "data length", "declares " + std::to_string(dataLength) + " bytes, past the end of the file (truncated bag?)");
    const auto op = fields.find("op");
    if (op == fields.end() || op->second.size() != 1) throw Error(where, "", "op", "missing");
    const int code = static_cast<unsigned char>(op->second[0]);
    if (code == 0x05) {  // chunk
      const std::uint32_t size = binaryField<std::uint32_t>(fields, "size", where);
      if (size > kMaxBagChunkBytes)
        throw Error(where, "", "size", "declares a chunk of " + formatByteCount(size) + ", more than " +
                                           formatByteCount(static_cast<double>(kMaxBagChunkBytes)));
      const auto compression = fields.find("compression");
      if (compression == fields.end()) throw Error(where, "", "compression", "missing");
      if (compression->second == "none") {
        if (size != dataLength) throw Error(where, "", "size", "differs from the chunk's data length");
        // The message records inside, as librosbag will read them from memory.
        std::uint64_t inner = 0;
        while (inner < size) {
          const std::string at = where + ", chunk offset " + std::to_string(inner);
          if (size - inner < 4) throw Error(at, "", "header length", "cut");
          const std::uint32_t h = bag.u32(dataAt + 4 + inner, at, "header length");
          if (h > size - inner - 4) throw Error(at, "", "header length", "runs past the chunk");
          if (h > kMaxRecordHeaderBytes) throw Error(at, "", "header length", "declares " + std::to_string(h) + " bytes");
          const auto innerFields = headerFields(bag.read(dataAt + 4 + inner + 4, h, at, "header"), at);
          if (size - inner - 4 - h < 4) throw Error(at, "", "data length", "cut");
          const std::uint32_t d = bag.u32(dataAt + 4 + inner + 4 + h, at, "data length");
          if (d > size - inner - 8 - h) throw Error(at, "", "data length", "declares " + std::to_string(d) + " bytes, past the chunk");
          if (d > kMaxBagMessageBytes)
            throw Error(at, "", "data length", "declares a message of " + formatByteCount(d) + ", more than " +
                                                  formatByteCount(static_cast<double>(kMaxBagMessageBytes)));
          if (isConnection(innerFields)) headerFields(bag.read(dataAt + 4 + inner + 8 + h, d, at, "connection"), at + " connection");
          inner += 8 + static_cast<std::uint64_t>(h) + d;
        }
      }
      lastChunkSize = size;
      lastChunkOpen = true;
      chunks.insert(pos);
    } else if (code == 0x04) {  // index of the preceding chunk: offsets into it
      const std::uint32_t count = binaryField<std::uint32_t>(fields, "count", where);
      if (static_cast<std::uint64_t>(count) * 12 != dataLength) throw Error(where, "", "count", "does not match the index data");
      if (!lastChunkOpen) throw Error(where, "", "", "an index with no chunk before it");
      const std::string entries = bag.read(dataAt + 4, dataLength, where, "index");
      for (std::uint32_t i = 0; i < count; ++i) {
        std::uint32_t offset = 0;
        std::memcpy(&offset, entries.data() + 12 * i + 8, 4);
        if (offset >= lastChunkSize) throw Error(where, "", "offset", "entry " + std::to_string(i) + " points past its chunk");
      }
    } else if (code == 0x03) {  // bag header: where librosbag looks for the index
      const std::uint64_t index = binaryField<std::uint64_t>(fields, "index_pos", where);
      if (index < magic.size() || index > bag.size()) throw Error(where, "", "index_pos", "points outside the file (truncated bag?)");
      if (!indexRef) indexRef.emplace(index, where);  // librosbag reads the first
    } else if (code == 0x06) {  // chunk info: where librosbag looks for a chunk
      chunkRefs.emplace_back(binaryField<std::uint64_t>(fields, "chunk_pos", where), where);
    } else if (code == 0x07) {  // connection: its data is another header, which librosbag parses as such
      headerFields(bag.read(dataAt + 4, dataLength, where, "connection"), where + " connection");
    }
    records.insert(pos);
    pos = dataAt + 4 + dataLength;
  }
  for (const auto& [at, where] : chunkRefs)
    if (!chunks.count(at)) throw Error(where, "", "chunk_pos", "points at no chunk");
  // librosbag reads the records from there on: it must be the start of one (or the end of an
  // empty bag), never the middle of a record whose bytes would be taken for lengths.
  if (indexRef && indexRef->first != bag.size() && !records.count(indexRef->first))
    throw Error(indexRef->second, "", "index_pos", "points inside a record, at no record's start");
}

}  // namespace mvreid::roswire
