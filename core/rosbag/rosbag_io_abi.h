#pragma once
// The C interface of the ROS bag plugin (libmvreid_rosbag_io.so, rosbag/plugin/): librosbag
// opens a bag and hands back its connections and its messages' raw bytes; decoding them stays in
// the program (rosbag/ros_wire). librosbag pulls in roslib, rospack, Python and Boost, whose
// loading cost every start of the program about 8 ms of CPU; in a plugin they are loaded only
// when a bag is imported.
// Plain C types only; no C++ exception crosses it. A call that fails writes librosbag's reason
// into `error` (at most error_size bytes, terminated).

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

// Raised whenever a function or its meaning changes; the loader refuses another version.
#define MVREID_ROSBAG_IO_ABI 1

int mvreid_rosbag_io_abi(void);

// The bag opened for reading, or NULL.
void* mvreid_rosbag_io_open(const char* path, char* error, size_t error_size);
void mvreid_rosbag_io_close(void* bag);

// The number of the bag's connections (a topic with a message type), or -1. Each one's topic,
// type and md5sum then stay valid while the bag is open.
long mvreid_rosbag_io_connection_count(void* bag, char* error, size_t error_size);
void mvreid_rosbag_io_connection(void* bag, size_t index, const char** topic, const char** type, const char** md5);

// The messages on `topics` in the order of their recording time, or NULL. `count` receives
// their number.
void* mvreid_rosbag_io_messages_open(void* bag, const char* const* topics, size_t topic_count, size_t* count,
                                     char* error, size_t error_size);
void mvreid_rosbag_io_messages_close(void* messages);

typedef struct mvreid_rosbag_io_message {
  const char* topic;  // valid until the next call on the messages
  const char* type;
  const char* md5;
  uint32_t sec, nsec;  // recording time
  uint32_t size;       // serialized bytes, as the bag declares them
} mvreid_rosbag_io_message;

// Moves to the next message and describes it: 1, 0 after the last, -1 on an error.
int mvreid_rosbag_io_messages_next(void* messages, mvreid_rosbag_io_message* message, char* error, size_t error_size);
// Copies the current message's serialized bytes (its `size` of them) into `out`: 1, or 0 on an
// error.
int mvreid_rosbag_io_messages_bytes(void* messages, unsigned char* out, char* error, size_t error_size);

#ifdef __cplusplus
}
#endif
