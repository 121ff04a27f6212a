#include "io/ros2/Ros2LogWriter.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/AtomicFile.h"
#include "io/ros/FrameCloudLayout.h"
#include "io/ros/RobotNamespaces.h"
#include "io/ros/RosTeamInfo.h"
#include "io/ros2/CdrWriter.h"
#include "io/ros2/McapWriter.h"
#include "io/ros2/Ros2MessageSchemas.h"

namespace ghostlab::io {

namespace {

using ros2::CdrWriter;

struct RosTime {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  std::uint64_t ns() const { return std::uint64_t(sec) * 1000000000ull + nanosec; }
};

RosTime rosTime(double t) {
  RosTime r;
  double s = std::floor(t);
  long long n = std::llround((t - s) * 1e9);
  if (n >= 1000000000) {
    s += 1;
    n -= 1000000000;
  }
  r.sec = std::int32_t(s);
  r.nanosec = std::uint32_t(n);
  return r;
}

void header(CdrWriter& w, const RosTime& t, const std::string& frame) {
  w.i32(t.sec);
  w.u32(t.nanosec);
  w.string(frame);
}

void pose(CdrWriter& w, const Eigen::Isometry3d& p) {
  const Eigen::Quaterniond q(p.linear());
  w.f64(p.translation().x());
  w.f64(p.translation().y());
  w.f64(p.translation().z());
  w.f64(q.x());
  w.f64(q.y());
  w.f64(q.z());
  w.f64(q.w());
}

void planarCovariance(CdrWriter& w, const Eigen::Matrix3d* c) {
  double cov[36] = {};
  if (c) {
    const int idx[3] = {0, 1, 5};
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) cov[6 * idx[r] + idx[k]] = (*c)(r, k);
  }
  for (double v : cov) w.f64(v);
}

std::vector<std::uint8_t> odometry(const RosTime& t, const std::string& frame, const std::string& child,
                                   const Eigen::Isometry3d& p) {
  CdrWriter w;
  header(w, t, frame);
  w.string(child);
  pose(w, p);
  planarCovariance(w, nullptr);
  for (int i = 0; i < 6 + 36; ++i) w.f64(0);  // twist and its covariance
  return w.data();
}

void pointField(CdrWriter& w, const char* name, std::uint32_t offset, std::uint8_t type) {
  w.string(name);
  w.u32(offset);
  w.u8(type);
  w.u32(1);
}

/// Collects the messages and writes them to one MCAP file.
class Ros2Export {
 public:
  Ros2Export(const Session& s, double origin) : s_(s), origin_(origin), ns_(robotNamespaces(s)) {}

  /// Writes the MCAP through `sink`; returns messages per topic (for metadata.yaml).
  std::map<std::string, std::pair<std::string, std::size_t>> write(
      const std::function<void(const std::uint8_t*, std::size_t)>& sink, Progress* progress) {
    ros2::McapWriter mcap(sink);
    std::map<std::string, std::uint16_t> schemas, channels;
    std::map<std::string, std::pair<std::string, std::size_t>> counts;
    auto emit = [&](const std::string& topic, const std::string& type, const RosTime& t, const std::vector<std::uint8_t>& d) {
      if (!channels.count(topic)) {
        if (!schemas.count(type)) schemas[type] = mcap.addSchema(type, "ros2msg", ros2::ros2msgSchema(type));
        channels[topic] = mcap.addChannel(topic, schemas[type], "cdr", type == "sensor_msgs/msg/PointCloud2");
      }
      mcap.addMessage(channels[topic], t.ns(), t.ns(), d.data(), d.size());
      auto& c = counts[topic];
      c.first = type;
      ++c.second;
    };

    const RosTime t0 = rosTime(origin_ + std::min(0.0, s_.startTime()));
    {
      TeamInfo info;
      info.name = s_.name;
      info.stampOrigin = origin_;
      info.robots = s_.robots;
      info.namespaces = ns_;
      info.room = s_.room;
      CdrWriter w;
      w.string(encodeTeamInfo(info));
      emit("/ghostlab/session", "std_msgs/msg/String", t0, w.data());
    }
    auto mount = [&](CdrWriter& w, std::size_t i, const RosTime& t) {
      header(w, t, ns_[i] + "/base_link");
      w.string(ns_[i] + "/sensor");
      const Eigen::Isometry3d& m = s_.robots[i].mount;
      const Eigen::Quaterniond q(m.linear());
      w.f64(m.translation().x());
      w.f64(m.translation().y());
      w.f64(m.translation().z());
      w.f64(q.x());
      w.f64(q.y());
      w.f64(q.z());
      w.f64(q.w());
    };
    {
      CdrWriter w;
      w.sequenceLength(s_.robots.size());
      for (std::size_t i = 0; i < s_.robots.size(); ++i) mount(w, i, t0);
      emit("/tf_static", "tf2_msgs/msg/TFMessage", t0, w.data());
    }

    const auto& frames = s_.frames();
    std::vector<std::size_t> order(frames.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return frames[a].meta.stamp < frames[b].meta.stamp; });
    const bool labels = s_.hasTruth();
    const std::uint32_t step = framePointStep(labels);
    for (std::size_t done = 0; done < order.size(); ++done) {
      const Frame& f = frames[order[done]];
      const std::size_t r = std::size_t(f.meta.robot);
      const std::string& n = ns_[r];
      const RosTime t = rosTime(origin_ + f.meta.stamp);
      {
        // The mount on /tf with every frame too (as the ROS 1 bag export): a log cut from the
        // middle, or a team joined late, still has it.
        CdrWriter w;
        w.sequenceLength(1);
        mount(w, r, t);
        emit("/tf", "tf2_msgs/msg/TFMessage", t, w.data());
      }
      emit("/" + n + "/odom", "nav_msgs/msg/Odometry", t,
           odometry(t, n + "/odom", n + "/base_link", f.meta.odometry.toIsometry()));
      {
        CdrWriter w;
        header(w, t, "map");
        pose(w, f.meta.sensorPose * s_.robots[r].mount.inverse());
        planarCovariance(w, &f.meta.covariance);
        emit("/" + n + "/pose", "geometry_msgs/msg/PoseWithCovarianceStamped", t, w.data());
      }
      if (f.meta.truth)
        emit("/" + n + "/ground_truth", "nav_msgs/msg/Odometry", t,
             odometry(t, "map", n + "/base_link", f.meta.truth->toIsometry()));
      CdrWriter w;
      header(w, t, n + "/sensor");
      w.u32(1);                        // height
      w.u32(std::uint32_t(f.count));   // width
      w.sequenceLength(labels ? 6 : 5);
      pointField(w, "x", 0, 7);
      pointField(w, "y", 4, 7);
      pointField(w, "z", 8, 7);
      pointField(w, "rgb", 12, 7);
      pointField(w, "intensity", 16, 7);
      if (labels) pointField(w, "label", 20, 2);
      w.boolean(false);  // is_bigendian
      w.u32(step);
      w.u32(step * std::uint32_t(f.count));
      w.sequenceLength(std::size_t(step) * f.count);
      std::uint8_t* out = w.reserve(std::size_t(step) * f.count);
      std::memset(out, 0, std::size_t(step) * f.count);
      packFramePoints(s_, f, labels, out);
      w.boolean(true);  // is_dense
      emit("/" + n + "/points", "sensor_msgs/msg/PointCloud2", t, w.data());
      if (progress) progress->step(double(done + 1) / double(order.size()));
    }
    mcap.finish();
    first_ = t0.ns();
    last_ = order.empty() ? first_ : rosTime(origin_ + frames[order.back()].meta.stamp).ns();
    return counts;
  }

  std::uint64_t first_ = 0, last_ = 0;

 private:
  const Session& s_;
  double origin_;
  std::vector<std::string> ns_;
};

}  // namespace

void writeMcapLog(const Session& s, const std::filesystem::path& file, Progress* progress, double origin) {
  AtomicFile out(file);
  Ros2Export(s, origin).write([&](const std::uint8_t* p, std::size_t n) { out.write(p, n); }, progress);
  out.commit();
}

void writeRosbag2Log(const Session& s, const std::filesystem::path& folder, Progress* progress, double origin) {
  AtomicDirectory dir(folder);
  try {
    const std::string name = folder.filename().empty() ? folder.parent_path().filename().string() : folder.filename().string();
    const std::string storage = name + "_0.mcap";
    Ros2Export exporter(s, origin);
    std::map<std::string, std::pair<std::string, std::size_t>> counts;
    {
      AtomicFile out(dir.path() / storage);
      counts = exporter.write([&](const std::uint8_t* p, std::size_t n) { out.write(p, n); }, progress);
      out.commit();
    }
    std::size_t total = 0;
    for (const auto& [topic, c] : counts) total += c.second;
    std::ostringstream y;
    y << "rosbag2_bagfile_information:\n"
      << "  version: 8\n"
      << "  storage_identifier: mcap\n"
      << "  duration:\n    nanoseconds: " << (exporter.last_ - exporter.first_) << "\n"
      << "  starting_time:\n    nanoseconds_since_epoch: " << exporter.first_ << "\n"
      << "  message_count: " << total << "\n"
      << "  topics_with_message_count:\n";
    for (const auto& [topic, c] : counts)
      y << "    - topic_metadata:\n"
        << "        name: " << topic << "\n"
        << "        type: " << c.first << "\n"
        << "        serialization_format: cdr\n"
        << "        offered_qos_profiles: \"\"\n"
        << "        type_description_hash: \"\"\n"
        << "      message_count: " << c.second << "\n";
    y << "  compression_format: \"\"\n"
      << "  compression_mode: \"\"\n"
      << "  relative_file_paths:\n    - " << storage << "\n"
      << "  files:\n    - path: " << storage << "\n"
      << "      starting_time:\n        nanoseconds_since_epoch: " << exporter.first_ << "\n"
      << "      duration:\n        nanoseconds: " << (exporter.last_ - exporter.first_) << "\n"
      << "      message_count: " << total << "\n"
      << "  custom_data: ~\n"
      << "  ros_distro: \"\"\n";
    writeFileAtomically(dir.path() / "metadata.yaml", y.str());
    dir.commit();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(dir.named(e.what()));
  }
}

}  // namespace ghostlab::io
