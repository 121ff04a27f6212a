#include "io/ros2/McapWriter.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>


#include "io/ros2/ChunkDecompressor.h"
#include "io/ros2/McapFormat.h"

namespace ghostlab::io::ros2 {

namespace {

using mcap::kMagic;

using mcap::crcOf;

/// One record's content, serialized little-endian as the specification lays it out.
class Record {
 public:
  explicit Record(std::uint8_t op) {
    b_.reserve(64);
    b_.assign(9, 0);
    b_[0] = op;
  }
  template <class T>
  Record& put(T v) {
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));
    b_.insert(b_.end(), raw, raw + sizeof(T));
    return *this;
  }
  Record& str(const std::string& s) {
    put(std::uint32_t(s.size()));
    b_.insert(b_.end(), s.begin(), s.end());
    return *this;
  }
  Record& bytes(const std::uint8_t* p, std::size_t n) {
    b_.insert(b_.end(), p, p + n);
    return *this;
  }
  /// The record with its opcode and content length.
  std::vector<std::uint8_t> done() {
    const std::uint64_t len = b_.size() - 9;
    std::memcpy(b_.data() + 1, &len, 8);
    return std::move(b_);
  }

 private:
  std::vector<std::uint8_t> b_;
};

/// A Map<uint16, uint64> field (uint32 byte length, then the pairs).
void putMap(Record& r, const std::map<std::uint16_t, std::uint64_t>& m) {
  r.put(std::uint32_t(m.size() * 10));
  for (const auto& [k, v] : m) r.put(k).put(v);
}

enum : std::uint8_t {
  OpHeader = 0x01, OpFooter = 0x02, OpSchema = 0x03, OpChannel = 0x04, OpMessage = 0x05, OpChunk = 0x06,
  OpMessageIndex = 0x07, OpChunkIndex = 0x08, OpStatistics = 0x0B, OpSummaryOffset = 0x0E, OpDataEnd = 0x0F,
};

}  // namespace

McapWriter::McapWriter(std::function<void(const std::uint8_t*, std::size_t)> sink, std::size_t chunkSize, int zstdLevel)
    : sink_(std::move(sink)), chunkSize_(std::max<std::size_t>(chunkSize, 1024)), zstdLevel_(zstdLevel) {
  emit(std::vector<std::uint8_t>(kMagic, kMagic + 8));
  emit(Record(OpHeader).str("ros2").str("ghostlab").done());
}

McapWriter::~McapWriter() = default;

void McapWriter::emit(const std::vector<std::uint8_t>& bytes) {
  sink_(bytes.data(), bytes.size());
  dataCrc_ = crcOf(dataCrc_, bytes.data(), bytes.size());
  position_ += bytes.size();
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& encoding, const std::string& data) {
  const auto id = std::uint16_t(schemaRecords_.size() + 1);
  std::vector<std::uint8_t> rec = Record(OpSchema)
                                      .put(id)
                                      .str(name)
                                      .str(encoding)
                                      .put(std::uint32_t(data.size()))
                                      .bytes(reinterpret_cast<const std::uint8_t*>(data.data()), data.size())
                                      .done();
  emit(rec);
  schemaRecords_.push_back(std::move(rec));
  return id;
}

std::uint16_t McapWriter::addChannel(const std::string& topic, std::uint16_t schemaId, const std::string& messageEncoding,
                                     bool bulk) {
  const auto id = std::uint16_t(channelRecords_.size() + 1);
  group_[id] = bulk ? 1 : 0;
  Record r(OpChannel);
  r.put(id).put(schemaId).str(topic).str(messageEncoding).put(std::uint32_t(0));  // empty metadata map
  std::vector<std::uint8_t> rec = r.done();
  emit(rec);
  channelRecords_.push_back(std::move(rec));
  return id;
}

void McapWriter::addMessage(std::uint16_t channelId, std::uint64_t logTime, std::uint64_t publishTime,
                            const std::uint8_t* data, std::size_t size) {
  if (finished_) throw std::logic_error("McapWriter: message after finish()");
  OpenChunk& c = chunks_[group_.count(channelId) ? group_[channelId] : 0];
  if (c.index.empty()) c.start = c.end = logTime;
  c.start = std::min(c.start, logTime);
  c.end = std::max(c.end, logTime);
  c.index[channelId].emplace_back(logTime, c.records.size());
  const std::vector<std::uint8_t> rec =
      Record(OpMessage).put(channelId).put(std::uint32_t(messages_)).put(logTime).put(publishTime).bytes(data, size).done();
  c.records.insert(c.records.end(), rec.begin(), rec.end());
  if (messages_ == 0) start_ = end_ = logTime;
  start_ = std::min(start_, logTime);
  end_ = std::max(end_, logTime);
  ++messages_;
  ++perChannel_[channelId];
  if (c.records.size() >= chunkSize_) flushChunk(c);
}

void McapWriter::flushChunk(OpenChunk& c) {
  if (c.index.empty()) return;
  const std::uint32_t crc = crcOf(0, c.records.data(), c.records.size());
  const bool zstd = zstdLevel_ > 0;
  const std::vector<std::uint8_t> packed = zstd ? compressZstd(c.records.data(), c.records.size(), zstdLevel_) : c.records;
  ChunkIndex ci{};
  ci.start = c.start;
  ci.end = c.end;
  ci.offset = position_;
  ci.compression = zstd ? "zstd" : "";
  ci.compressedSize = packed.size();
  ci.uncompressedSize = c.records.size();
  const std::vector<std::uint8_t> rec = Record(OpChunk)
                                            .put(c.start)
                                            .put(c.end)
                                            .put(std::uint64_t(c.records.size()))
                                            .put(crc)
                                            .str(ci.compression)
                                            .put(std::uint64_t(packed.size()))
                                            .bytes(packed.data(), packed.size())
                                            .done();
  emit(rec);
  ci.length = rec.size();
  const std::uint64_t indexStart = position_;
  for (auto& [channel, entries] : c.index) {
    std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    Record r(OpMessageIndex);
    r.put(channel).put(std::uint32_t(entries.size() * 16));
    for (const auto& [t, off] : entries) r.put(t).put(off);
    ci.indexOffsets[channel] = position_;
    emit(r.done());
  }
  ci.indexLength = position_ - indexStart;
  chunkIndexes_.push_back(std::move(ci));
  c.records.clear();
  c.index.clear();
}

void McapWriter::finish() {
  if (finished_) return;
  flushChunk(chunks_[0]);
  flushChunk(chunks_[1]);
  finished_ = true;
  emit(Record(OpDataEnd).put(dataCrc_).done());

  // The summary: groups of one opcode each, then one Summary Offset per group.
  const std::uint64_t summaryStart = position_;
  std::uint32_t summaryCrc = 0;
  auto summaryEmit = [&](const std::vector<std::uint8_t>& rec) {
    sink_(rec.data(), rec.size());
    summaryCrc = crcOf(summaryCrc, rec.data(), rec.size());
    position_ += rec.size();
  };
  struct Group {
    std::uint8_t op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](std::uint8_t op, const std::vector<std::vector<std::uint8_t>>& records) {
    if (records.empty()) return;
    const std::uint64_t start = position_;
    for (const auto& r : records) summaryEmit(r);
    groups.push_back({op, start, position_ - start});
  };
  group(OpSchema, schemaRecords_);
  group(OpChannel, channelRecords_);
  {
    Record s(OpStatistics);
    s.put(messages_)
        .put(std::uint16_t(schemaRecords_.size()))
        .put(std::uint32_t(channelRecords_.size()))
        .put(std::uint32_t(0))  // attachments
        .put(std::uint32_t(0))  // metadata
        .put(std::uint32_t(chunkIndexes_.size()))
        .put(start_)
        .put(end_);
    putMap(s, perChannel_);
    group(OpStatistics, {s.done()});
  }
  std::vector<std::vector<std::uint8_t>> indexes;
  for (const ChunkIndex& ci : chunkIndexes_) {
    Record r(OpChunkIndex);
    r.put(ci.start).put(ci.end).put(ci.offset).put(ci.length);
    putMap(r, ci.indexOffsets);
    r.put(ci.indexLength).str(ci.compression).put(ci.compressedSize).put(ci.uncompressedSize);
    indexes.push_back(r.done());
  }
  group(OpChunkIndex, indexes);
  const std::uint64_t offsetsStart = position_;
  for (const Group& g : groups) summaryEmit(Record(OpSummaryOffset).put(g.op).put(g.start).put(g.length).done());

  // Footer: the summary CRC covers the summary, the summary offsets and the footer up to
  // (and including) summary_offset_start.
  std::vector<std::uint8_t> footer = Record(OpFooter).put(summaryStart).put(offsetsStart).put(std::uint32_t(0)).done();
  summaryCrc = crcOf(summaryCrc, footer.data(), footer.size() - 4);
  std::memcpy(footer.data() + footer.size() - 4, &summaryCrc, 4);
  sink_(footer.data(), footer.size());
  sink_(kMagic, 8);
  position_ += footer.size() + 8;
}

}  // namespace ghostlab::io::ros2
