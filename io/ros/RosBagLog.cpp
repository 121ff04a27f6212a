#include "io/ros/RosBagLog.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <rosbag/bag.h>
#include <rosbag/view.h>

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

namespace {

/// Walks a bag's records (u32 header length, header, u32 data length, data) from after the
/// version line to the end, each header's fields (u32 length, name=value), a connection's
/// header, and the records inside an uncompressed chunk. Refuses any length that claims
/// more than holds it, an index entry that points anywhere but at a record of its chunk
/// (inside an uncompressed chunk; inside the size a compressed one declares), and a bag
/// header's index position or a chunk info's chunk position where no such record begins.
/// rosbag allocates and copies what a record or field claims before checking, and reads
/// where an index or position says (found by fuzzing: a connection header claiming 2.3 GB,
/// a field running past its header or a connection's, an index entry past its chunk's end,
/// a damaged version line; tests/fuzz/regressions/ros_bag). Reads the headers only, the
/// indexes, the connections, and uncompressed chunks.
void checkBagRecords(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) return;  // rosbag's open says why
  // The version line as rosbag reads it (a line "#ROS<name> V<major>.<minor>", the records
  // from after it): a bag of another version, or none, is left for rosbag's open to refuse.
  // (Not only "#ROSBAG V2.0\n": rosbag takes "#ROSBAG V2.0" and anything up to a newline
  // further on, whose records this walk then skipped; a fuzz finding.)
  // Like rosbag, the line runs to the first '\n', however far, and is read as a C string.
  std::string line;
  for (int c; (c = std::fgetc(f.get())) != EOF && c != '\n';) line += char(c);
  char name[100];
  int major = 0, minor = 0;
  if (std::sscanf(line.c_str(), "#ROS%99s V%d.%d", name, &major, &minor) != 3 || major * 100 + minor != 200) return;
  const std::uint64_t first = std::uint64_t(std::ftell(f.get()));
  std::fseek(f.get(), 0, SEEK_END);
  const std::uint64_t size = std::uint64_t(std::ftell(f.get()));
  auto refuse = [&](std::uint64_t at, const std::string& what) {
    throw std::runtime_error(path + ": not a readable ROS bag (" + what + ", at byte " + std::to_string(at) + ")");
  };
  auto u32Of = [](const std::string& v) {
    std::uint32_t x = 0;
    if (v.size() == 4) std::memcpy(&x, v.data(), 4);
    return x;
  };
  auto u64Of = [](const std::string& v) {
    std::uint64_t x = 0;
    if (v.size() == 8) std::memcpy(&x, v.data(), 8);
    return x;
  };
  // Where rosbag's open jumps to: the bag header's index_pos (the connection and chunk info
  // records, read from there on) and each chunk info's chunk_pos, checked against where the
  // file's records and chunks begin once all are walked.
  std::vector<std::uint64_t> recordStarts, chunkStarts;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> indexPositions, chunkPositions;  // (where it is said, position)
  // The last chunk: what the index records after it may point into.
  struct Chunk {
    bool seen = false, plain = false;  // plain: uncompressed, its records walked
    std::uint64_t size = 0;            // its uncompressed size, as its header says
    std::vector<std::uint64_t> starts;  // (plain) where its records begin, in order
  } chunk;
  // The fields (u32 length, name=value) of a record header, or of a connection record's
  // data (the connection header, which rosbag parses the same way).
  auto forEachField = [&](const std::string& header, std::uint64_t at,
                          const std::function<void(const std::string&, std::string)>& onField) {
    for (std::size_t p = 0; p < header.size();) {
      if (header.size() - p < 4) refuse(at, "a header field cut short");
      std::uint32_t flen;
      std::memcpy(&flen, header.data() + p, 4);
      if (flen > header.size() - p - 4) refuse(at, "a header field of " + std::to_string(flen) + " bytes, longer than its header");
      const std::string field = header.substr(p + 4, flen);
      const std::size_t eq = field.find('=');
      if (eq == std::string::npos) refuse(at, "a header field without '='");
      onField(field.substr(0, eq), field.substr(eq + 1));
      p += 4 + std::size_t(flen);
    }
  };
  // Records in bytes [begin, end) of `bytes` (a chunk's data) or, with bytes empty, of the
  // file; `starts` (if given) gets where each begins.
  std::function<void(const std::string&, std::uint64_t, std::uint64_t, std::uint64_t, std::vector<std::uint64_t>*)> walk =
      [&](const std::string& bytes, std::uint64_t begin, std::uint64_t end, std::uint64_t base,
          std::vector<std::uint64_t>* starts) {
        auto read = [&](std::uint64_t at, std::uint64_t n, std::string& out) {
          if (!bytes.empty() || base) {
            out = bytes.substr(std::size_t(at), std::size_t(n));
            return;
          }
          out.resize(std::size_t(n));
          if (std::fseek(f.get(), long(at), SEEK_SET) != 0 || std::fread(out.data(), 1, std::size_t(n), f.get()) != n)
            refuse(at, "the file ends inside a record");
        };
        std::uint64_t at = begin;
        std::string buf;
        while (at < end) {
          const std::uint64_t recordAt = at;
          if (starts) starts->push_back(at);
          if (end - at < 4) refuse(base + at, "a record cut short");
          read(at, 4, buf);
          std::uint32_t hlen;
          std::memcpy(&hlen, buf.data(), 4);
          if (hlen > end - at - 4) refuse(base + at, "a record header of " + std::to_string(hlen) + " bytes, more than is left");
          std::string header;
          read(at + 4, hlen, header);
          std::string op, compression, sizeField, countField, indexPosField, chunkPosField;
          forEachField(header, base + at, [&](const std::string& name, std::string value) {
            if (name == "op") op = std::move(value);
            else if (name == "compression") compression = std::move(value);
            else if (name == "size") sizeField = std::move(value);
            else if (name == "count") countField = std::move(value);
            else if (name == "index_pos") indexPosField = std::move(value);
            else if (name == "chunk_pos") chunkPosField = std::move(value);
          });
          at += 4 + std::uint64_t(hlen);
          if (end - at < 4) refuse(base + at, "a record without its data length");
          read(at, 4, buf);
          std::uint32_t dlen;
          std::memcpy(&dlen, buf.data(), 4);
          if (dlen > end - at - 4) refuse(base + at, "record data of " + std::to_string(dlen) + " bytes, more than is left");
          // op codes: 0x03 bag header, 0x04 index data, 0x05 chunk, 0x06 chunk info, 0x07 connection.
          const char code = op.size() == 1 ? op[0] : 0;
          if (code == '\x07') {  // a connection: its data is a header too
            std::string data;
            read(at + 4, dlen, data);
            forEachField(data, base + at, [](const std::string&, std::string) {});
          }
          if (bytes.empty() && !base) {  // (the file's own records, not a chunk's)
            if (code == '\x03') indexPositions.emplace_back(recordAt, u64Of(indexPosField));
            if (code == '\x06') chunkPositions.emplace_back(recordAt, u64Of(chunkPosField));
            if (code == '\x05') {
              chunkStarts.push_back(recordAt);
              chunk = Chunk{true, compression == "none", u32Of(sizeField), {}};
              if (chunk.plain) {
                std::string data;
                read(at + 4, dlen, data);
                walk(data, 0, data.size(), at + 4, &chunk.starts);
              }
            }
            if (code == '\x04') {  // index data: (time, offset in the chunk) each
              const std::uint64_t count = u32Of(countField);
              if (!chunk.seen) refuse(base + at, "an index before any chunk");
              if (count * 12 != dlen)
                refuse(base + at, "an index of " + std::to_string(count) + " entries in " + std::to_string(dlen) + " bytes");
              std::string data;
              read(at + 4, dlen, data);
              for (std::uint64_t k = 0; k < count; ++k) {
                const std::uint32_t offset = u32Of(data.substr(std::size_t(12 * k + 8), 4));
                const bool atRecord = chunk.plain ? std::binary_search(chunk.starts.begin(), chunk.starts.end(), offset)
                                                  : std::uint64_t(offset) + 8 <= chunk.size;
                if (!atRecord)
                  refuse(base + at, "an index entry at byte " + std::to_string(offset) + " of a chunk of " +
                                        std::to_string(chunk.size) + " bytes, not at one of its records");
              }
            }
          }
          at += 4 + std::uint64_t(dlen);
        }
      };
  walk({}, first, size, 0, &recordStarts);
  for (const auto& [at, pos] : indexPositions)  // (0: the bag was not closed; rosbag says so)
    if (pos && !std::binary_search(recordStarts.begin(), recordStarts.end(), pos))
      refuse(at, "the bag header's index position " + std::to_string(pos) + " is not where a record begins");
  for (const auto& [at, pos] : chunkPositions)
    if (!std::binary_search(chunkStarts.begin(), chunkStarts.end(), pos))
      refuse(at, "a chunk info's chunk position " + std::to_string(pos) + " is not where a chunk begins");
}

}  // namespace

RosBagLog::RosBagLog(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  checkBagRecords(path);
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
