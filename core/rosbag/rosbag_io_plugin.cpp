#include "rosbag/rosbag_io_plugin.hpp"

#include <mutex>

#include "rosbag/rosbag_io_abi.h"
#include "util/error.hpp"
#include "util/plugin_library.hpp"

namespace mvreid {
namespace {

struct Plugin {
  int (*abi)() = nullptr;
  void* (*open)(const char*, char*, size_t) = nullptr;
  void (*close)(void*) = nullptr;
  long (*connectionCount)(void*, char*, size_t) = nullptr;
  void (*connection)(void*, size_t, const char**, const char**, const char**) = nullptr;
  void* (*messagesOpen)(void*, const char* const*, size_t, size_t*, char*, size_t) = nullptr;
  void (*messagesClose)(void*) = nullptr;
  int (*messagesNext)(void*, mvreid_rosbag_io_message*, char*, size_t) = nullptr;
  int (*messagesBytes)(void*, unsigned char*, char*, size_t) = nullptr;
  std::string problem;  // why it could not be loaded ("" when loaded)
};

Plugin load() {
  Plugin p;
  const PluginLibrary lib =
      openPluginLibrary("the ROS bag plugin", kRosbagIoPluginName, "MVREID_ROSBAG_IO_PLUGIN", MVREID_ROSBAG_IO_BUILD_DIR);
  if (!lib.problem.empty()) {
    p.problem = lib.problem;
    return p;
  }
  p.problem = pluginInterfaceProblem("the ROS bag plugin", lib,
                                     bindPluginFunction(lib, "mvreid_rosbag_io_abi", p.abi) &&
                                     bindPluginFunction(lib, "mvreid_rosbag_io_open", p.open) &&
                                     bindPluginFunction(lib, "mvreid_rosbag_io_close", p.close) &&
                                     bindPluginFunction(lib, "mvreid_rosbag_io_connection_count", p.connectionCount) &&
                                     bindPluginFunction(lib, "mvreid_rosbag_io_connection", p.connection) &&
                                     bindPluginFunction(lib, "mvreid_rosbag_io_messages_open", p.messagesOpen) &&
                                     bindPluginFunction(lib, "mvreid_rosbag_io_messages_close", p.messagesClose) &&
                                     bindPluginFunction(lib, "mvreid_rosbag_io_messages_next", p.messagesNext) &&
                                     bindPluginFunction(lib, "mvreid_rosbag_io_messages_bytes", p.messagesBytes),
                                     p.abi, MVREID_ROSBAG_IO_ABI);
  return p;  // kept loaded for the life of the process
}

// Loaded once; `bag` is the file that needed it.
const Plugin& plugin(const std::string& bag) {
  static std::once_flag once;
  static Plugin p;
  std::call_once(once, [] { p = load(); });
  if (!p.problem.empty()) throw Error(bag, "", "", "a ROS bag needs " + p.problem);
  return p;
}

}  // namespace

RosbagFile::RosbagFile(const std::string& path) : path_(path) {
  const Plugin& p = plugin(path_);
  bag_ = p.open(path_.c_str(), error_, sizeof error_);
  if (!bag_) throw Error(path_, "", "", std::string("cannot open the bag: ") + error_);
}

RosbagFile::~RosbagFile() {
  if (messages_) plugin(path_).messagesClose(messages_);
  if (bag_) plugin(path_).close(bag_);
}

void RosbagFile::fail(const char* what) const { throw Error(path_, "", "", std::string("cannot read the bag: ") + what); }

std::vector<BagConnection> RosbagFile::connections() {
  const Plugin& p = plugin(path_);
  const long n = p.connectionCount(bag_, error_, sizeof error_);
  if (n < 0) fail(error_);
  std::vector<BagConnection> out;
  for (long i = 0; i < n; ++i) {
    const char *topic = nullptr, *type = nullptr, *md5 = nullptr;
    p.connection(bag_, static_cast<std::size_t>(i), &topic, &type, &md5);
    out.push_back({topic, type, md5});
  }
  return out;
}

std::size_t RosbagFile::selectTopics(const std::vector<std::string>& topics) {
  const Plugin& p = plugin(path_);
  if (messages_) p.messagesClose(messages_);
  std::vector<const char*> names;
  for (const std::string& t : topics) names.push_back(t.c_str());
  std::size_t count = 0;
  messages_ = p.messagesOpen(bag_, names.data(), names.size(), &count, error_, sizeof error_);
  if (!messages_) fail(error_);
  return count;
}

bool RosbagFile::next(BagMessage& message) {
  if (!messages_) return false;
  mvreid_rosbag_io_message m{};
  const int r = plugin(path_).messagesNext(messages_, &m, error_, sizeof error_);
  if (r < 0) fail(error_);
  if (r == 0) return false;
  message.topic = m.topic;
  message.type = m.type;
  message.md5 = m.md5;
  message.sec = m.sec;
  message.nsec = m.nsec;
  message.size = m.size;
  return true;
}

std::vector<unsigned char> RosbagFile::bytes(const BagMessage& message) {
  std::vector<unsigned char> out(message.size);
  if (!plugin(path_).messagesBytes(messages_, out.data(), error_, sizeof error_)) fail(error_);
  return out;
}

}  // namespace mvreid
