#pragma once
// Import of a ROS bag into a dataset folder. librosbag is reached through the bag plugin
// (rosbag_io_plugin.hpp, libmvreid_rosbag_io.so); the messages are decoded here (ros_wire.hpp).

#include <filesystem>
#include <string>
#include <vector>

#include "dataset/dataset.hpp"
#include "dataset/synchronisation.hpp"
#include "util/progress.hpp"

namespace mvreid {

// ROS bag with sensor_msgs/Image and sensor_msgs/CameraInfo topics (one camera per image topic;
// its CameraInfo gives the intrinsics). Extrinsics from `calibration` if given, else identity
// for every camera (recorded as such in the calibration source).
struct RosbagImportOptions {
  std::filesystem::path bag;
  std::vector<std::string> imageTopics;  // empty = every sensor_msgs/Image topic
  std::filesystem::path calibration;     // optional, camera ids = sanitised topic names
  SyncOptions sync;
  std::string name;
};
bool rosbagImportAvailable();  // false when built without librosbag
Dataset importRosbag(const RosbagImportOptions& options, const std::filesystem::path& output,
                     const Progress& progress = {});

// Camera id from a ROS topic: "/cam1/image_raw" -> "cam1" (the namespace), else sanitised.
std::string cameraIdFromTopic(const std::string& topic);

}  // namespace mvreid
