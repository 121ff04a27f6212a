#include "io/ros/RosBagLog.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "io/ros/RosBagCheck.h"
#include "io/ros/RosConvert.h"

namespace ghostlab::io {

namespace {

template <class Header>
LogHeader headerOf(const Header& h) {
  LogHeader out;
  out.stamp = h.stamp.toSec();
  out.frameId = ros1::str(h.frame_id);
  out.seq = h.seq;
  out.hasSeq = true;
  return out;
}

template <class Scan>
void copyScanLimits(const Scan& m, LaserScanData& s) {
  s.angleMin = m.angle_min;
  s.angleMax = m.angle_max;
  s.angleIncrement = m.angle_increment;
  s.timeIncrement = m.time_increment;
  s.scanTime = m.scan_time;
  s.rangeMin = m.range_min;
  s.rangeMax = m.range_max;
}

class BagCursor : public LogCursor {
 public:
  BagCursor(const rosbag::Bag& bag, const std::vector<std::string>& topics, std::string path)
      : view_(bag, rosbag::TopicQuery(topics)), it_(view_.begin()), path_(std::move(path)) {}

  bool next(LogMessage& out) override {
    if (it_ == view_.end()) return false;
    const rosbag::MessageInstance& m = *it_;
    out = LogMessage{};
    out.topic = m.getTopic();
    out.datatype = m.getDataType();
    out.logTime = m.getTime().toSec();
    out.index = counts_[out.topic]++;
    try {
      // In memory a message takes more than on the wire, but boundedly: 4 bytes of a
      // MultiEchoLaserScan's echo count become a 24-byte vector, 13 of a PointField about 48.
      const ros1::AllocationBound bound(16 * std::size_t(m.size()) + 4096);
      decode(m, out);
    } catch (const ros::Exception& e) {  // (ROS's serializer: a message shorter than it says)
      throw atMessage(out, e);
    } catch (const std::length_error& e) {  // (RosAllocator: a length longer than the message)
      throw atMessage(out, e);
    }
    ++it_;
    return true;
  }

 private:
  std::runtime_error atMessage(const LogMessage& out, const std::exception& e) const {
    return std::runtime_error(path_ + ": " + out.topic + " message " + std::to_string(out.index) + ": " + e.what());
  }

  /// The message as M; rosbag gives none when the record's type or md5sum is not M's (a
  /// damaged connection record: found by fuzzing, tests/fuzz/regressions/ros_bag).
  template <class M>
  static boost::shared_ptr<M> as(const rosbag::MessageInstance& m) {
    boost::shared_ptr<M> p = m.instantiate<M>();
    if (!p)
      throw std::runtime_error(m.getTopic() + ": a message that is not the " + m.getDataType() +
                               " its connection names (the md5sum or the type does not match)");
    return p;
  }

  void decode(const rosbag::MessageInstance& m, LogMessage& out) {
    const std::string& type = out.datatype;
    if (type == "sensor_msgs/PointCloud2") {
      cloud_ = as<ros1::PointCloud2>(m);
      out.kind = LogMessageKind::PointCloud2;
      out.header = headerOf(cloud_->header);
      out.cloud = ros1::viewOf(*cloud_);
    } else if (type == "sensor_msgs/LaserScan") {
      auto s = as<ros1::LaserScan>(m);
      out.kind = LogMessageKind::LaserScan;
      out.header = headerOf(s->header);
      copyScanLimits(*s, out.scan);
      out.scan.ranges.assign(s->ranges.begin(), s->ranges.end());
      out.scan.intensities.assign(s->intensities.begin(), s->intensities.end());
    } else if (type == "sensor_msgs/MultiEchoLaserScan") {
      auto s = as<ros1::MultiEchoLaserScan>(m);
      out.kind = LogMessageKind::LaserScan;
      out.header = headerOf(s->header);
      copyScanLimits(*s, out.scan);
      const bool intensities = s->intensities.size() == s->ranges.size();
      for (std::size_t i = 0; i < s->ranges.size(); ++i) {  // the first echo of each beam
        const auto& echoes = s->ranges[i].echoes;
        out.scan.ranges.push_back(echoes.empty() ? NAN : echoes.front());
        if (intensities) {
          const auto& is = s->intensities[i].echoes;
          out.scan.intensities.push_back(is.empty() ? 0.0f : is.front());
        }
      }
    } else if (type == "nav_msgs/Odometry") {
      auto o = as<ros1::Odometry>(m);
      out.kind = LogMessageKind::Odometry;
      out.header = headerOf(o->header);
      out.pose = ros1::stampedPoseOf(out.header.stamp, o->pose.pose, o->pose.covariance);
      out.childFrame = ros1::str(o->child_frame_id);
    } else if (type == "geometry_msgs/PoseWithCovarianceStamped") {
      auto p = as<ros1::PoseWithCovarianceStamped>(m);
      out.kind = LogMessageKind::PoseWithCovarianceStamped;
      out.header = headerOf(p->header);
      out.pose = ros1::stampedPoseOf(out.header.stamp, p->pose.pose, p->pose.covariance);
    } else if (type == "geometry_msgs/PoseStamped") {
      auto p = as<ros1::PoseStamped>(m);
      out.kind = LogMessageKind::PoseStamped;
      out.header = headerOf(p->header);
      const std::array<double, 36> zero{};
      out.pose = ros1::stampedPoseOf(out.header.stamp, p->pose, zero);
    } else if (type == "tf2_msgs/TFMessage" || type == "tf/tfMessage") {
      auto t = as<ros1::TFMessage>(m);
      out.kind = LogMessageKind::Transforms;
      for (const auto& ts : t->transforms)
        out.transforms.push_back({ros1::str(ts.header.frame_id), ros1::str(ts.child_frame_id),
                                  ros1::isometryOf(ts.transform), ts.header.stamp.toSec()});
    } else if (type == "std_msgs/String") {
      auto s = as<ros1::String>(m);
      out.kind = LogMessageKind::String;
      out.text = ros1::str(s->data);
    }
  }

  rosbag::View view_;
  rosbag::View::iterator it_;
  std::string path_;
  std::map<std::string, std::size_t> counts_;
  boost::shared_ptr<ros1::PointCloud2> cloud_;  // owns the bytes out.cloud points into
};

}  // namespace

struct RosBagLog::Impl {
  std::string path;
  rosbag::Bag bag;
  std::vector<TopicInfo> topics;
};

RosBagLog::RosBagLog(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  checkBagRecords(path);  // (rosbag reads what a record claims, unchecked)
  try {
    impl_->bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(path + ": not a readable ROS bag (" + e.what() + ")");
  }
  rosbag::View all(impl_->bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) {
    const TopicInfo t{c->topic, c->datatype};
    auto& ts = impl_->topics;
    if (std::none_of(ts.begin(), ts.end(), [&](const TopicInfo& x) { return x.topic == t.topic; })) ts.push_back(t);
  }
}

RosBagLog::~RosBagLog() = default;

std::string RosBagLog::path() const { return impl_->path; }
std::vector<TopicInfo> RosBagLog::topics() const { return impl_->topics; }

std::size_t RosBagLog::messageCount(const std::string& topic) const {
  return rosbag::View(impl_->bag, rosbag::TopicQuery(topic)).size();
}

std::unique_ptr<LogCursor> RosBagLog::read(const std::vector<std::string>& topics, ReadPattern) const {
  return std::make_unique<BagCursor>(impl_->bag, topics, impl_->path);
}

}  // namespace ghostlab::io
