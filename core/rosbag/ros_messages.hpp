#pragma once

// ROS message types as the rosbag importer reads them (and its test writes them). Only
// meaningful when Debian's librosbag was found (MVREID_HAVE_ROSBAG).

#include <memory>

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

namespace mvreid::rosmsg {

// The generated message headers and ROS's serialisers spell their member types through
// Allocator::rebind, which C++20 removed from std::allocator; an allocator that keeps rebind
// gives the same members and the same wire format.
template <class T>
struct RebindAllocator : std::allocator<T> {
  using value_type = T;
  RebindAllocator() noexcept = default;
  template <class U>
  RebindAllocator(const RebindAllocator<U>&) noexcept {}
  template <class U>
  struct rebind {
    using other = RebindAllocator<U>;
  };
};

using ImageMessage = sensor_msgs::Image_<RebindAllocator<void>>;
using CameraInfoMessage = sensor_msgs::CameraInfo_<RebindAllocator<void>>;

}  // namespace mvreid::rosmsg
