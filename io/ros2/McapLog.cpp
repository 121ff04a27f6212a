#include "io/ros2/McapLog.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "io/ros2/CdrMessages.h"
#include "io/ros2/CdrReader.h"
#include "io/ros2/McapReader.h"

namespace ghostlab::io::ros2 {

namespace {

/// A channel is read when its schema is defined (or it has none on purpose).
bool readable(const McapReader& r, const McapChannel& c) { return c.schemaId == 0 || r.schemaOf(c) != nullptr; }

std::string datatypeOf(const McapReader& r, const McapChannel& c) {
  const McapSchema* s = r.schemaOf(c);
  return s ? rosDatatype(s->name) : std::string();
}

class McapLogCursor : public LogCursor {
 public:
  McapLogCursor(std::shared_ptr<McapReader> reader, const std::vector<std::string>& topics, bool readAhead)
      : reader_(std::move(reader)) {
    std::set<std::uint16_t> ids;
    for (const McapChannel& c : reader_->channels()) {
      if (!readable(*reader_, c) || std::find(topics.begin(), topics.end(), c.topic) == topics.end()) continue;
      ids.insert(c.id);
      channels_.emplace(c.id, Channel{c.topic, datatypeOf(*reader_, c), c.messageEncoding});
    }
    stream_ = reader_->messages(ids, readAhead);
  }

  bool next(LogMessage& out) override {
    McapMessage m;
    if (!stream_->next(m)) return false;
    const Channel& c = channels_.at(m.channelId);
    out = LogMessage{};
    out.topic = c.topic;
    out.datatype = c.datatype;
    out.logTime = double(m.logTime) * 1e-9;
    out.index = counts_[c.topic]++;
    if (kindOfDatatype(c.datatype) != LogMessageKind::Other && c.encoding != "cdr")
      fail(out, "message encoding '" + c.encoding + "' is not cdr");
    try {
      decodeCdrMessage(m.data, m.size, out);
    } catch (const CdrError& e) {
      fail(out, e.what());
    }
    return true;
  }

 private:
  struct Channel {
    std::string topic, datatype, encoding;
  };
  [[noreturn]] void fail(const LogMessage& m, const std::string& what) const {
    throw std::runtime_error(reader_->path() + ": " + m.topic + " message " + std::to_string(m.index) + " (" +
                             m.datatype + "): " + what);
  }

  std::shared_ptr<McapReader> reader_;
  std::map<std::uint16_t, Channel> channels_;
  std::map<std::string, std::size_t> counts_;
  std::unique_ptr<McapMessageStream> stream_;
};

}  // namespace

McapLog::McapLog(const std::filesystem::path& file) : reader_(std::make_shared<McapReader>(file)) {}
McapLog::~McapLog() = default;

std::string McapLog::path() const { return reader_->path(); }

std::vector<TopicInfo> McapLog::topics() const {
  std::vector<TopicInfo> out;
  for (const McapChannel& c : reader_->channels()) {
    if (!readable(*reader_, c)) continue;
    if (std::none_of(out.begin(), out.end(), [&](const TopicInfo& t) { return t.topic == c.topic; }))
      out.push_back({c.topic, datatypeOf(*reader_, c)});
  }
  return out;
}

std::size_t McapLog::messageCount(const std::string& topic) const {
  std::size_t n = 0;
  for (const McapChannel& c : reader_->channels())
    if (c.topic == topic && readable(*reader_, c)) n += std::size_t(reader_->messageCount(c.id));
  return n;
}

std::unique_ptr<LogCursor> McapLog::read(const std::vector<std::string>& topics, ReadPattern pattern) const {
  return std::make_unique<McapLogCursor>(reader_, topics, pattern == ReadPattern::Stream);
}

std::vector<std::string> McapLog::warnings() const {
  std::vector<std::string> out;
  for (const std::string& w : reader_->warnings()) out.push_back(reader_->path() + ": " + w);
  return out;
}

}  // namespace ghostlab::io::ros2
