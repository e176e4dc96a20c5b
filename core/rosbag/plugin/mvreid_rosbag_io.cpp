// libmvreid_rosbag_io.so: librosbag behind the C interface of rosbag/rosbag_io_abi.h, loaded by
// rosbag/rosbag_io_plugin.cpp on first use.

#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <ros/serialization.h>

#include "rosbag/rosbag_io_abi.h"
#include "util/plugin_error.hpp"

namespace {

using mvreid::reportPluginError;

struct Bag {
  rosbag::Bag bag;
  std::vector<const rosbag::ConnectionInfo*> connections;
  std::unique_ptr<rosbag::View> all;  // owns the connections listed
};

struct Messages {
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator it;
  bool started = false;
  std::uint32_t size = 0;  // the current message's, as described
};

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int mvreid_rosbag_io_abi(void) { return MVREID_ROSBAG_IO_ABI; }

__attribute__((visibility("default"))) void* mvreid_rosbag_io_open(const char* path, char* error, size_t error_size) {
  try {
    auto b = std::make_unique<Bag>();
    b->bag.open(path, rosbag::bagmode::Read);
    return b.release();
  } catch (const std::exception& e) {
    reportPluginError(e.what(), error, error_size);
  } catch (...) {
    reportPluginError("unknown error", error, error_size);
  }
  return nullptr;
}

__attribute__((visibility("default"))) void mvreid_rosbag_io_close(void* bag) {
  try {
    delete static_cast<Bag*>(bag);
  } catch (...) {
  }
}

__attribute__((visibility("default"))) long mvreid_rosbag_io_connection_count(void* bag, char* error, size_t error_size) {
  try {
    auto* b = static_cast<Bag*>(bag);
    b->all = std::make_unique<rosbag::View>(b->bag);
    b->connections = b->all->getConnections();
    return static_cast<long>(b->connections.size());
  } catch (const std::exception& e) {
    reportPluginError(e.what(), error, error_size);
  } catch (...) {
    reportPluginError("unknown error", error, error_size);
  }
  return -1;
}

__attribute__((visibility("default"))) void mvreid_rosbag_io_connection(void* bag, size_t index, const char** topic,
                                                                       const char** type, const char** md5) {
  const rosbag::ConnectionInfo* c = static_cast<Bag*>(bag)->connections.at(index);
  *topic = c->topic.c_str();
  *type = c->datatype.c_str();
  *md5 = c->md5sum.c_str();
}

__attribute__((visibility("default"))) void* mvreid_rosbag_io_messages_open(void* bag, const char* const* topics,
                                                                           size_t topic_count, size_t* count, char* error,
                                                                           size_t error_size) {
  try {
    auto m = std::make_unique<Messages>();
    std::vector<std::string> wanted(topics, topics + topic_count);
    m->view = std::make_unique<rosbag::View>(static_cast<Bag*>(bag)->bag, rosbag::TopicQuery(wanted));
    *count = m->view->size();
    return m.release();
  } catch (const std::exception& e) {
    reportPluginError(e.what(), error, error_size);
  } catch (...) {
    reportPluginError("unknown error", error, error_size);
  }
  return nullptr;
}

__attribute__((visibility("default"))) void mvreid_rosbag_io_messages_close(void* messages) {
  try {
    delete static_cast<Messages*>(messages);
  } catch (...) {
  }
}

__attribute__((visibility("default"))) int mvreid_rosbag_io_messages_next(void* messages, mvreid_rosbag_io_message* message,
                                                                         char* error, size_t error_size) {
  try {
    auto* m = static_cast<Messages*>(messages);
    if (!m->started) {
      m->it = m->view->begin();
      m->started = true;
    } else {
      ++m->it;
    }
    if (m->it == m->view->end()) return 0;
    const rosbag::MessageInstance& i = *m->it;
    message->topic = i.getTopic().c_str();
    message->type = i.getDataType().c_str();
    message->md5 = i.getMD5Sum().c_str();
    message->sec = i.getTime().sec;
    message->nsec = i.getTime().nsec;
    m->size = i.size();
    message->size = m->size;
    return 1;
  } catch (const std::exception& e) {
    reportPluginError(e.what(), error, error_size);
  } catch (...) {
    reportPluginError("unknown error", error, error_size);
  }
  return -1;
}

__attribute__((visibility("default"))) int mvreid_rosbag_io_messages_bytes(void* messages, unsigned char* out, char* error,
                                                                          size_t error_size) {
  try {
    auto* m = static_cast<Messages*>(messages);
    ros::serialization::OStream stream(out, m->size);
    m->it->write(stream);
    return 1;
  } catch (const std::exception& e) {
    reportPluginError(e.what(), error, error_size);
  } catch (...) {
    reportPluginError("unknown error", error, error_size);
  }
  return 0;
}

}  // extern "C"
