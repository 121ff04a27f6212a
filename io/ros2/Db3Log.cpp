#include "io/ros2/Db3Log.h"

#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>

#include <sqlite3.h>
#include <zstd.h>

#include "io/ros2/CdrMessages.h"
#include "io/ros2/CdrReader.h"

namespace ghostlab::io::ros2 {

namespace {

/// A read-only connection and its statements, closed on destruction.
class Database {
 public:
  explicit Database(const std::string& path) : path_(path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error(path + ": no such file");
    // immutable=1: never write, lock or create journal files beside a recorded log.
    const std::string uri = "file:" + encode(std::filesystem::absolute(path).string()) + "?mode=ro&immutable=1";
    if (sqlite3_open_v2(uri.c_str(), &db_, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr) != SQLITE_OK) {
      const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      throw std::runtime_error(path + ": cannot open as SQLite (" + why + ")");
    }
  }
  ~Database() { sqlite3_close(db_); }
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  sqlite3_stmt* prepare(const std::string& sql) const {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) != SQLITE_OK)
      throw std::runtime_error(path_ + ": not a rosbag2 database (" + sqlite3_errmsg(db_) + ")");
    return s;
  }
  /// Steps a statement: true for a row, false when done; throws on an error.
  bool step(sqlite3_stmt* s) const {
    const int rc = sqlite3_step(s);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(path_ + ": SQLite read failed (" + sqlite3_errmsg(db_) + ")");
  }

 private:
  static std::string encode(const std::string& p) {
    std::string out;
    for (unsigned char c : p) {
      if (c == '%' || c == '?' || c == '#') {
        char b[4];
        std::snprintf(b, sizeof b, "%%%02X", c);
        out += b;
      } else {
        out += char(c);
      }
    }
    return out;
  }
  std::string path_;
  sqlite3* db_ = nullptr;
};

struct Statement {
  sqlite3_stmt* s;
  ~Statement() { sqlite3_finalize(s); }
};

std::string text(sqlite3_stmt* s, int col) {
  const unsigned char* t = sqlite3_column_text(s, col);
  return t ? std::string(reinterpret_cast<const char*>(t)) : std::string();
}

class Db3Cursor : public LogCursor {
 public:
  Db3Cursor(const std::string& path, bool zstd, const std::vector<Db3Log::Topic>& all, const std::vector<std::string>& wanted)
      : path_(path), zstd_(zstd), db_(path) {
    std::string ids;
    for (const Db3Log::Topic& t : all) {
      if (std::find(wanted.begin(), wanted.end(), t.name) == wanted.end()) continue;
      topics_.emplace(t.id, t);
      ids += (ids.empty() ? "" : ",") + std::to_string(t.id);
    }
    // Order by time with only the small columns; the data is fetched one row at a time,
    // so SQLite never sorts the blobs.
    order_.s = db_.prepare("SELECT id, topic_id, timestamp FROM messages WHERE topic_id IN (" + ids +
                           ") ORDER BY timestamp, id");
    data_.s = db_.prepare("SELECT data FROM messages WHERE id = ?");
  }

  bool next(LogMessage& out) override {
    if (!db_.step(order_.s)) return false;
    const std::int64_t id = sqlite3_column_int64(order_.s, 0);
    const Db3Log::Topic& t = topics_.at(sqlite3_column_int64(order_.s, 1));
    out = LogMessage{};
    out.topic = t.name;
    out.datatype = t.datatype;
    out.logTime = double(sqlite3_column_int64(order_.s, 2)) * 1e-9;
    out.index = counts_[t.name]++;
    sqlite3_reset(data_.s);
    sqlite3_bind_int64(data_.s, 1, id);
    if (!db_.step(data_.s)) fail(out, "row " + std::to_string(id) + " vanished");
    const auto* bytes = static_cast<const std::uint8_t*>(sqlite3_column_blob(data_.s, 0));
    std::size_t size = std::size_t(sqlite3_column_bytes(data_.s, 0));
    if (kindOfDatatype(t.datatype) != LogMessageKind::Other && t.serialization != "cdr")
      fail(out, "serialization_format '" + t.serialization + "' is not cdr");
    if (zstd_ && kindOfDatatype(t.datatype) != LogMessageKind::Other) {
      const unsigned long long n = ZSTD_getFrameContentSize(bytes, size);
      if (n == ZSTD_CONTENTSIZE_ERROR || n == ZSTD_CONTENTSIZE_UNKNOWN || n > (std::uint64_t(1) << 32))
        fail(out, "data is not a zstd frame with its size (compression_mode MESSAGE)");
      if (const std::string why = unzstd(bytes, size, std::size_t(n)); !why.empty()) fail(out, why);
      bytes = plain_.data();
      size = plain_.size();
    }
    try {
      decodeCdrMessage(bytes, size, out);  // the blob stays valid until the next step/reset
    } catch (const CdrError& e) {
      fail(out, e.what());
    }
    return true;
  }

 private:
  /// Decompresses one zstd frame of `claimed` bytes (its header's content size) into plain_,
  /// which grows with what the frame really gives: a header claiming gigabytes allocates
  /// nothing until the data delivers them. "" or what is wrong.
  std::string unzstd(const std::uint8_t* in, std::size_t size, std::size_t claimed) {
    if (!dctx_) dctx_.reset(ZSTD_createDCtx());
    if (!dctx_) return "zstd: out of memory";
    ZSTD_DCtx_reset(dctx_.get(), ZSTD_reset_session_only);
    plain_.resize(std::min(claimed, 4 * size + 65536));
    ZSTD_inBuffer src{in, size, 0};
    ZSTD_outBuffer dst{plain_.data(), plain_.size(), 0};
    for (;;) {
      const std::size_t ret = ZSTD_decompressStream(dctx_.get(), &dst, &src);
      if (ZSTD_isError(ret)) return std::string("zstd: ") + ZSTD_getErrorName(ret);
      if (ret == 0) break;  // the frame is complete
      if (dst.pos < dst.size) {
        if (src.pos == src.size) return "zstd: the data ends inside its frame";
        continue;
      }
      if (dst.size == claimed) return "zstd: decompresses to more than its frame header's " + std::to_string(claimed) + " bytes";
      plain_.resize(std::min(claimed, 2 * dst.size));
      dst.dst = plain_.data();
      dst.size = plain_.size();
    }
    if (dst.pos != claimed)
      return "zstd: decompresses to " + std::to_string(dst.pos) + " bytes, its frame header says " + std::to_string(claimed);
    if (src.pos != src.size) return "zstd: bytes after its frame";
    return {};
  }
  [[noreturn]] void fail(const LogMessage& m, const std::string& what) const {
    throw std::runtime_error(path_ + ": " + m.topic + " message " + std::to_string(m.index) + " (" + m.datatype +
                             "): " + what);
  }
  std::string path_;
  bool zstd_;
  Database db_;
  Statement order_{nullptr}, data_{nullptr};
  std::map<std::int64_t, Db3Log::Topic> topics_;
  std::map<std::string, std::size_t> counts_;
  std::vector<std::uint8_t> plain_;
  std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> dctx_{nullptr, &ZSTD_freeDCtx};
};

}  // namespace

Db3Log::Db3Log(const std::filesystem::path& file, bool zstdMessages) : path_(file.string()), zstdMessages_(zstdMessages) {
  Database db(path_);
  {
    Statement s{db.prepare("SELECT id, name, type, serialization_format FROM topics ORDER BY id")};
    while (db.step(s.s)) {
      Topic t;
      t.id = sqlite3_column_int64(s.s, 0);
      t.name = text(s.s, 1);
      t.datatype = rosDatatype(text(s.s, 2));
      t.serialization = text(s.s, 3);
      topics_.push_back(std::move(t));
    }
  }
  Statement s{db.prepare("SELECT topic_id, COUNT(*) FROM messages GROUP BY topic_id")};
  while (db.step(s.s)) {
    const std::int64_t id = sqlite3_column_int64(s.s, 0);
    auto it = std::find_if(topics_.begin(), topics_.end(), [&](const Topic& t) { return t.id == id; });
    if (it == topics_.end()) continue;  // messages of a topic the table does not list: never read
    it->count = std::size_t(sqlite3_column_int64(s.s, 1));
  }
}

Db3Log::~Db3Log() = default;

std::string Db3Log::path() const { return path_; }

std::vector<TopicInfo> Db3Log::topics() const {
  std::vector<TopicInfo> out;
  for (const Topic& t : topics_)
    if (std::none_of(out.begin(), out.end(), [&](const TopicInfo& x) { return x.topic == t.name; }))
      out.push_back({t.name, t.datatype});
  return out;
}

std::size_t Db3Log::messageCount(const std::string& topic) const {
  std::size_t n = 0;
  for (const Topic& t : topics_)
    if (t.name == topic) n += t.count;
  return n;
}

std::unique_ptr<LogCursor> Db3Log::read(const std::vector<std::string>& topics, ReadPattern) const {
  return std::make_unique<Db3Cursor>(path_, zstdMessages_, topics_, topics);
}

}  // namespace ghostlab::io::ros2
