#include "io/ros/RosBagWriter.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <set>
#include <vector>
#include <stdexcept>

#include <sys/statvfs.h>

#include <rosbag/bag.h>

#include "io/AtomicFile.h"

#include "io/ros/FrameCloudLayout.h"
#include "io/ros/RobotNamespaces.h"
#include "io/ros/RosConvert.h"
#include "io/ros/RosTeamInfo.h"

namespace ghostlab::io {

namespace {
ros1::PointField field(const char* name, std::uint32_t offset, std::uint8_t type) {
  ros1::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = type;
  f.count = 1;
  return f;
}
}  // namespace

void writeRosBag(const Session& s, const std::string& path, Progress* progress, double origin) {
  const std::vector<std::string> ns = robotNamespaces(s);
  // rosbag writes to a path of its choosing: it gets the atomic temporary's, and the bag
  // replaces `path` only once it is whole (a kill or a full disk leaves the old file).
  AtomicFile out{std::filesystem::path(path)};
  const std::string temp = out.temporaryPath().string();
  // On a failed write rosbag's destructor would close the bag again, and a second failure
  // (a full disk) would throw out of it and end the process: a bag that failed is kept
  // open for the process's life instead (one small object and one file handle).
  auto owned = std::make_unique<rosbag::Bag>();
  rosbag::Bag& bag = *owned;
  struct Abandon {
    std::unique_ptr<rosbag::Bag>& bag;
    bool done = false;
    ~Abandon() {
      if (done || !bag) return;
      try {
        bag->close();
      } catch (const rosbag::BagException&) {
        // Never destroyed (a destructor at exit would throw again), yet reachable.
        static auto* failed = new std::vector<std::unique_ptr<rosbag::Bag>>;
        failed->push_back(std::move(bag));
      }
    }
  } abandon{owned};
  try {
    bag.open(temp, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(path + ": cannot write the bag (" + e.what() + ")");
  }
  try {
    const ros::Time t0(origin + std::min(0.0, s.startTime()));
    TeamInfo info;
    info.name = s.name;
    info.stampOrigin = origin;
    info.robots = s.robots;
    info.namespaces = ns;
    info.room = s.room;
    ros1::String team;
    team.data = encodeTeamInfo(info).c_str();
    bag.write("/ghostlab/session", t0, team);

    auto mountOf = [&](std::size_t i, const ros::Time& stamp) {
      ros1::TransformStamped t;
      t.header.stamp = stamp;
      t.header.frame_id = (ns[i] + "/base_link").c_str();
      t.child_frame_id = (ns[i] + "/sensor").c_str();
      const Eigen::Isometry3d& m = s.robots[i].mount;
      const Eigen::Quaterniond q(m.linear());
      t.transform.translation.x = m.translation().x();
      t.transform.translation.y = m.translation().y();
      t.transform.translation.z = m.translation().z();
      t.transform.rotation.w = q.w();
      t.transform.rotation.x = q.x();
      t.transform.rotation.y = q.y();
      t.transform.rotation.z = q.z();
      return t;
    };
    ros1::TFMessage mounts;
    for (std::size_t i = 0; i < s.robots.size(); ++i) mounts.transforms.push_back(mountOf(i, t0));
    bag.write("/tf_static", t0, mounts);

    const bool labels = s.hasTruth();
    const std::uint32_t step = framePointStep(labels);
    const auto& frames = s.frames();
    std::vector<std::uint32_t> seq(s.robots.size(), 0);  // per topic, from 0, as a publisher counts
    for (std::size_t fi = 0; fi < frames.size(); ++fi) {
      const Frame& f = frames[fi];
      const std::size_t r = std::size_t(f.meta.robot);
      const ros::Time stamp(origin + f.meta.stamp);
      const std::string& n = ns[r];

      // The mount on /tf with every frame too (the habit of tf1's static_transform_publisher):
      // a bag cut from the middle, or a team joined late, still has it.
      ros1::TFMessage mount;
      mount.transforms.push_back(mountOf(r, stamp));
      bag.write("/tf", stamp, mount);

      ros1::Odometry odom;
      odom.header.stamp = stamp;
      odom.header.frame_id = (n + "/odom").c_str();
      odom.child_frame_id = (n + "/base_link").c_str();
      ros1::setPose(odom.pose.pose, f.meta.odometry.toIsometry());
      bag.write("/" + n + "/odom", stamp, odom);

      ros1::PoseWithCovarianceStamped pose;
      pose.header.stamp = stamp;
      pose.header.frame_id = "map";
      ros1::setPose(pose.pose.pose, f.meta.sensorPose * s.robots[r].mount.inverse());
      ros1::setPlanarCovariance(pose.pose.covariance, f.meta.covariance);
      bag.write("/" + n + "/pose", stamp, pose);

      if (f.meta.truth) {
        ros1::Odometry gt;
        gt.header.stamp = stamp;
        gt.header.frame_id = "map";
        gt.child_frame_id = (n + "/base_link").c_str();
        ros1::setPose(gt.pose.pose, f.meta.truth->toIsometry());
        bag.write("/" + n + "/ground_truth", stamp, gt);
      }

      ros1::PointCloud2 pc;
      pc.header.stamp = stamp;
      pc.header.frame_id = (n + "/sensor").c_str();
      pc.header.seq = seq[r]++;
      pc.height = 1;
      pc.width = std::uint32_t(f.count);
      pc.is_bigendian = false;
      pc.is_dense = true;
      pc.point_step = step;
      pc.row_step = step * pc.width;
      pc.fields = {field("x", 0, 7), field("y", 4, 7), field("z", 8, 7), field("rgb", 12, 7),
                   field("intensity", 16, 7)};
      if (labels) pc.fields.push_back(field("label", 20, 2));
      pc.data.assign(std::size_t(pc.row_step), 0);
      packFramePoints(s, f, labels, pc.data.data());
      bag.write("/" + n + "/points", stamp, pc);
      if (progress && !frames.empty()) progress->step(double(fi + 1) / double(frames.size()));
    }
    const std::uint64_t written = bag.getSize();
    bag.close();
    // rosbag does not report a failed write of its buffered data (it ignores what fclose
    // says), so the file is checked here: as long as written, and it reads back.
    std::error_code ec;
    const std::uintmax_t onDisk = std::filesystem::file_size(temp, ec);
    if (ec || onDisk < written)
      throw rosbag::BagIOException("the file is shorter than what was written (" + std::to_string(ec ? 0 : onDisk) +
                                   " of " + std::to_string(written) + " bytes)");
    abandon.done = true;
    rosbag::Bag check;
    check.open(temp, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    // rosbag's errors do not say why a write failed; a disk with no room left is the usual.
    struct statvfs disk {};
    const bool full = ::statvfs(temp.c_str(), &disk) == 0 && std::uint64_t(disk.f_bavail) * disk.f_bsize < (64u << 10);
    throw std::runtime_error(path + ": writing the bag failed" + (full ? std::string(": ") + std::strerror(ENOSPC) : "") + " (" +
                             e.what() + ")");
  }
  out.commit();
}

}  // namespace ghostlab::io
