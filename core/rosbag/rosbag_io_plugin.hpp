#pragma once
// A ROS bag read through the plugin libmvreid_rosbag_io.so (rosbag/rosbag_io_abi.h), loaded on
// first use so that a program that imports no bag never loads librosbag and the libraries
// behind it. The plugin is found as util/plugin_library.hpp says; MVREID_ROSBAG_IO_PLUGIN names
// another file. A plugin that cannot be loaded is an Error naming the bag and the plugin.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mvreid {

// The plugin's file name.
inline constexpr const char* kRosbagIoPluginName = "libmvreid_rosbag_io.so";

struct BagConnection {
  std::string topic, type, md5;
};

struct BagMessage {
  std::string topic, type, md5;
  std::uint32_t sec = 0, nsec = 0;  // recording time
  std::uint32_t size = 0;           // serialized bytes, as declared
  double time() const { return static_cast<double>(sec) + 1e-9 * static_cast<double>(nsec); }
};

class RosbagFile {
public:
  // Opens the bag: an Error naming `path` when the plugin cannot be loaded ("a ROS bag needs the
  // ROS bag plugin ...") or librosbag cannot open it ("cannot open the bag: ...").
  explicit RosbagFile(const std::string& path);
  ~RosbagFile();
  RosbagFile(const RosbagFile&) = delete;
  RosbagFile& operator=(const RosbagFile&) = delete;

  // Errors while reading are "cannot read the bag: ..." naming the bag.
  std::vector<BagConnection> connections();

  // Starts a pass over the messages on `topics`, in recording time order; their number.
  std::size_t selectTopics(const std::vector<std::string>& topics);
  // The next message of the pass; false after the last.
  bool next(BagMessage& message);
  // The current message's serialized bytes (message.size of them; the caller checks the size).
  std::vector<unsigned char> bytes(const BagMessage& message);

private:
  [[noreturn]] void fail(const char* what) const;
  std::string path_;
  void* bag_ = nullptr;
  void* messages_ = nullptr;
  char error_[512] = {};
};

}  // namespace mvreid
