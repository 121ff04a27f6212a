#pragma once
// ROS 1 message types as GhostLab uses them. Included by io/ros/*.cpp only (ROS headers are
// heavy and must not leak into widely included headers).
//
// Debian's generated message headers name `ContainerAllocator::template rebind<T>::other`,
// which std::allocator<void> lost in C++20, so the stock `sensor_msgs::PointCloud2`
// (PointCloud2_<std::allocator<void>>) does not compile here. The message templates, their
// serializers and traits are generic in the allocator, so they are instantiated with
// RosAllocator, a std::allocator that keeps `rebind`. Wire format, MD5 sums and data types
// are unchanged: bags and topics interoperate with every other ROS 1 tool.
//
// A message read from a file is bounded by its size, not by what its lengths claim: ROS's
// serializers resize a vector (or a string) to the length its prefix gives before reading
// what it holds, so one damaged length asked for 558 GB (a fuzz finding, a tf message in a
// bag). While an AllocationBound lives, RosAllocator refuses any one allocation above it on
// that thread (std::length_error) before asking the heap.
#include <cstddef>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace ghostlab::io::ros1 {
inline thread_local std::size_t allocationLimit = std::numeric_limits<std::size_t>::max();  // bytes, one allocation

/// Bounds this thread's RosAllocator allocations to `bytes` each while it lives.
class AllocationBound {
 public:
  explicit AllocationBound(std::size_t bytes) : before_(allocationLimit) { allocationLimit = bytes; }
  ~AllocationBound() { allocationLimit = before_; }
  AllocationBound(const AllocationBound&) = delete;
  AllocationBound& operator=(const AllocationBound&) = delete;

 private:
  std::size_t before_;
};

template <class T>
struct RosAllocator : std::allocator<T> {
  using value_type = T;
  RosAllocator() noexcept = default;
  template <class U>
  RosAllocator(const RosAllocator<U>&) noexcept {}
  template <class U>
  struct rebind {
    using other = RosAllocator<U>;
  };
  T* allocate(std::size_t n) {
    if (n > allocationLimit / sizeof(T))
      throw std::length_error("a length in the message claims more than the whole message holds (" +
                              std::to_string(n) + " elements of " + std::to_string(sizeof(T)) + " bytes)");
    return std::allocator<T>::allocate(n);
  }
};
template <class T, class U>
bool operator==(const RosAllocator<T>&, const RosAllocator<U>&) {
  return true;
}
template <class T, class U>
bool operator!=(const RosAllocator<T>&, const RosAllocator<U>&) {
  return false;
}
}  // namespace ghostlab::io::ros1

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/MultiEchoLaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/PointField.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

namespace ghostlab::io::ros1 {
using Alloc = RosAllocator<void>;
using PointCloud2 = sensor_msgs::PointCloud2_<Alloc>;
using PointField = sensor_msgs::PointField_<Alloc>;
using Odometry = nav_msgs::Odometry_<Alloc>;
using PoseWithCovarianceStamped = geometry_msgs::PoseWithCovarianceStamped_<Alloc>;
using PoseStamped = geometry_msgs::PoseStamped_<Alloc>;
using LaserScan = sensor_msgs::LaserScan_<Alloc>;
using MultiEchoLaserScan = sensor_msgs::MultiEchoLaserScan_<Alloc>;
using TransformStamped = geometry_msgs::TransformStamped_<Alloc>;
using TFMessage = tf2_msgs::TFMessage_<Alloc>;  // same MD5 as tf/tfMessage
using String = std_msgs::String_<Alloc>;
}  // namespace ghostlab::io::ros1
