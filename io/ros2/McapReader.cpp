#include "io/ros2/McapReader.h"

#include <algorithm>
#include <cstring>
#include <deque>
#include <mutex>
#include <queue>
#include <stdexcept>
#include <unordered_map>


#include "io/ros2/ChunkDecompressor.h"
#include "io/ros2/McapFormat.h"
#include "io/ros2/OrderedPrefetch.h"
#include "io/ros2/RandomAccessFile.h"

namespace ghostlab::io::ros2 {

namespace {

using mcap::kMagic;
constexpr std::size_t kRecordHeader = 9;  // opcode + uint64 content length

enum Op : std::uint8_t {
  OpHeader = 0x01, OpFooter = 0x02, OpSchema = 0x03, OpChannel = 0x04, OpMessage = 0x05, OpChunk = 0x06,
  OpMessageIndex = 0x07, OpChunkIndex = 0x08, OpAttachment = 0x09, OpAttachmentIndex = 0x0A,
  OpStatistics = 0x0B, OpMetadata = 0x0C, OpMetadataIndex = 0x0D, OpSummaryOffset = 0x0E, OpDataEnd = 0x0F,
};

const char* opName(std::uint8_t op) {
  switch (op) {
    case OpHeader: return "Header";
    case OpFooter: return "Footer";
    case OpSchema: return "Schema";
    case OpChannel: return "Channel";
    case OpMessage: return "Message";
    case OpChunk: return "Chunk";
    case OpMessageIndex: return "Message Index";
    case OpChunkIndex: return "Chunk Index";
    case OpAttachment: return "Attachment";
    case OpAttachmentIndex: return "Attachment Index";
    case OpStatistics: return "Statistics";
    case OpMetadata: return "Metadata";
    case OpMetadataIndex: return "Metadata Index";
    case OpSummaryOffset: return "Summary Offset";
    case OpDataEnd: return "Data End";
    default: return "unknown";
  }
}

std::uint64_t le64(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

using mcap::crcOf;

/// Reads the fields of one record's content; throws when a field runs past it.
struct Fields {
  const std::uint8_t* p;
  std::size_t n, pos = 0;
  const char* record;

  void need(std::size_t k) const {
    if (k > n - pos)
      throw std::runtime_error(std::string(record) + " record of " + std::to_string(n) + " bytes ends inside a field");
  }
  template <class T>
  T prim() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, p + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  std::uint8_t u8() { return prim<std::uint8_t>(); }
  std::uint16_t u16() { return prim<std::uint16_t>(); }
  std::uint32_t u32() { return prim<std::uint32_t>(); }
  std::uint64_t u64() { return prim<std::uint64_t>(); }
  std::string str() {
    const std::uint32_t k = u32();
    need(k);
    std::string s(reinterpret_cast<const char*>(p + pos), k);
    pos += k;
    return s;
  }
  /// A uint32-length-prefixed block (a map or array): its bytes.
  Fields block() {
    const std::uint32_t k = u32();
    need(k);
    Fields f{p + pos, k, 0, record};
    pos += k;
    return f;
  }
  bool done() const { return pos >= n; }
};

McapSchema parseSchema(const std::uint8_t* p, std::size_t n) {
  Fields f{p, n, 0, "Schema"};
  McapSchema s;
  s.id = f.u16();
  s.name = f.str();
  s.encoding = f.str();
  s.data = f.str();
  return s;
}

McapChannel parseChannel(const std::uint8_t* p, std::size_t n) {
  Fields f{p, n, 0, "Channel"};
  McapChannel c;
  c.id = f.u16();
  c.schemaId = f.u16();
  c.topic = f.str();
  c.messageEncoding = f.str();
  f.block();  // metadata
  return c;
}

struct ChunkHeader {
  std::uint64_t start = 0, end = 0, uncompressedSize = 0;
  std::uint32_t crc = 0;
  std::string compression;
  std::size_t recordsOffset = 0;  // within the record content
  std::uint64_t recordsSize = 0;
};

ChunkHeader parseChunkHeader(const std::uint8_t* p, std::size_t n) {
  Fields f{p, n, 0, "Chunk"};
  ChunkHeader h;
  h.start = f.u64();
  h.end = f.u64();
  h.uncompressedSize = f.u64();
  h.crc = f.u32();
  h.compression = f.str();
  h.recordsSize = f.u64();
  h.recordsOffset = f.pos;
  if (h.recordsSize > n - f.pos)
    throw std::runtime_error("Chunk records field of " + std::to_string(h.recordsSize) + " bytes is longer than its record");
  return h;
}

/// Where messages are: a chunk, or a Message record outside any chunk.
struct Block {
  bool chunk = false;
  std::uint64_t offset = 0, length = 0;  // the whole record in the file
  std::uint64_t start = 0, end = 0;      // log times of its messages
  std::set<std::uint16_t> channels;      // empty = not known (read the block to find out)
  std::uint64_t uncompressedSize = 0;    // of a chunk's records, as its index claims (0: not known)
};

/// A block that cannot be read (a CRC mismatch, data that does not decompress, an index
/// that points at something else): its messages are skipped, the rest of the log is read.
struct DamagedBlock : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Calls `onRecord(op, content, size, offsetInChunk)` for each record of decompressed chunk data.
template <class F>
void forEachRecord(const std::vector<std::uint8_t>& data, F&& onRecord) {
  std::size_t pos = 0;
  while (pos < data.size()) {
    if (data.size() - pos < kRecordHeader)
      throw std::runtime_error("chunk data ends inside a record header at chunk offset " + std::to_string(pos));
    const std::uint8_t op = data[pos];
    const std::uint64_t len = le64(&data[pos + 1]);
    if (len > data.size() - pos - kRecordHeader)
      throw std::runtime_error(std::string(opName(op)) + " record at chunk offset " + std::to_string(pos) + " claims " +
                               std::to_string(len) + " bytes, more than the chunk holds");
    onRecord(op, &data[pos + kRecordHeader], std::size_t(len), pos);
    pos += kRecordHeader + std::size_t(len);
  }
}

}  // namespace

struct McapReader::Impl {
  std::string path;
  std::uint64_t fileSize = 0;
  std::vector<McapChannel> channels;
  std::unordered_map<std::uint16_t, std::size_t> channelIndex;
  std::map<std::uint16_t, McapSchema> schemas;
  std::map<std::uint16_t, std::uint64_t> counts;
  std::vector<Block> blocks;  // sorted by start time, then file position
  std::vector<std::string> warnings;
  bool indexed = false;
  /// Chunk buffers, kept across the reads of this file (the pose pass, the cloud pass).
  std::shared_ptr<OrderedPrefetch::Pool> buffers = std::make_shared<OrderedPrefetch::Pool>(16);
  /// What reading found after open (a damaged chunk skipped), without the path.
  mutable std::mutex readWarningsMutex;
  mutable std::vector<std::string> readWarnings;
  void warnOnRead(std::string w) const {
    std::lock_guard<std::mutex> lock(readWarningsMutex);
    if (std::find(readWarnings.begin(), readWarnings.end(), w) == readWarnings.end()) readWarnings.push_back(std::move(w));
  }
  /// "/robot0/points, /tf" for a block's channels (or "unknown channels").
  std::string topicsOf(const Block& b) const {
    std::string out;
    for (std::uint16_t ch : b.channels) {
      auto it = channelIndex.find(ch);
      out += (out.empty() ? "" : ", ") + (it == channelIndex.end() ? "channel " + std::to_string(ch) : channels[it->second].topic);
    }
    return out.empty() ? "unknown channels" : out;
  }
  /// The chunks read last (block index, records), for the reads that start where another
  /// began: the first message of each robot's clouds, then the cloud pass.
  mutable std::mutex recentMutex;
  mutable std::deque<std::pair<std::size_t, std::shared_ptr<const std::vector<std::uint8_t>>>> recent;
  static constexpr std::size_t kRecentChunks = 4;

  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(path + ": " + what); }

  void addSchema(McapSchema s) {
    if (s.id == 0) return;  // invalid by the spec: ignored
    schemas.emplace(s.id, std::move(s));
  }
  void addChannel(McapChannel c) {
    if (channelIndex.count(c.id)) return;
    channelIndex.emplace(c.id, channels.size());
    channels.push_back(std::move(c));
  }

  void open(const RandomAccessFile& file);
  bool openFromSummary(const RandomAccessFile& file);
  void scan(const RandomAccessFile& file);
  void readChunk(const RandomAccessFile& file, const Block& b, std::vector<std::uint8_t>& records,
                 std::vector<std::uint8_t>& scratch) const;
  void finish();
};

void McapReader::Impl::open(const RandomAccessFile& file) {
  fileSize = file.size();
  if (fileSize < 8) fail("not an MCAP file (" + std::to_string(fileSize) + " bytes, no magic)");
  std::uint8_t magic[8];
  file.read(0, 8, magic);
  if (std::memcmp(magic, kMagic, 5) != 0) fail("not an MCAP file (no MCAP magic at the start)");
  if (magic[5] != kMagic[5]) fail("MCAP major version '" + std::string(1, char(magic[5])) + "' is not 0");
  if (std::memcmp(magic, kMagic, 8) != 0) fail("not an MCAP file (bad magic)");
  if (!openFromSummary(file)) {
    channels.clear();
    channelIndex.clear();
    schemas.clear();
    counts.clear();
    blocks.clear();
    scan(file);
  }
  finish();
}

bool McapReader::Impl::openFromSummary(const RandomAccessFile& file) {
  constexpr std::uint64_t footerRecord = kRecordHeader + 20;
  if (fileSize < 8 + footerRecord + 8) return false;
  const std::uint64_t footerPos = fileSize - 8 - footerRecord;
  std::uint8_t tail[footerRecord + 8];
  file.read(footerPos, sizeof tail, tail);
  if (std::memcmp(tail + footerRecord, kMagic, 8) != 0 || tail[0] != OpFooter || le64(tail + 1) != 20) return false;
  const std::uint64_t summaryStart = le64(tail + kRecordHeader);
  std::uint32_t summaryCrc;
  std::memcpy(&summaryCrc, tail + kRecordHeader + 16, 4);
  if (summaryStart == 0) return false;  // no summary section
  if (summaryStart < 8 || summaryStart >= footerPos)
    fail("footer's summary_start " + std::to_string(summaryStart) + " lies outside the file");
  std::vector<std::uint8_t> summary;
  file.read(summaryStart, std::size_t(footerPos - summaryStart), summary);
  if (summaryCrc != 0) {
    std::uint32_t crc = crcOf(0, summary.data(), summary.size());
    crc = crcOf(crc, tail, kRecordHeader + 16);
    if (crc != summaryCrc) fail("summary CRC mismatch (footer says " + std::to_string(summaryCrc) + ", bytes give " +
                                std::to_string(crc) + ")");
  }
  bool haveStats = false;
  std::uint64_t statsMessages = 0;
  std::map<std::uint16_t, std::uint64_t> statsCounts;
  struct IndexedChunk {
    Block block;
    std::map<std::uint16_t, std::uint64_t> messageIndex;  // channel -> offset of its Message Index
  };
  std::vector<IndexedChunk> chunks;
  std::size_t pos = 0;
  try {
    while (pos < summary.size()) {
      if (summary.size() - pos < kRecordHeader) fail("summary ends inside a record header");
      const std::uint8_t op = summary[pos];
      const std::uint64_t len = le64(&summary[pos + 1]);
      if (len > summary.size() - pos - kRecordHeader)
        fail(std::string("summary ") + opName(op) + " record at byte " + std::to_string(summaryStart + pos) +
             " runs past the footer");
      const std::uint8_t* c = &summary[pos + kRecordHeader];
      const std::size_t n = std::size_t(len);
      if (op == OpSchema) addSchema(parseSchema(c, n));
      else if (op == OpChannel) addChannel(parseChannel(c, n));
      else if (op == OpChunkIndex) {
        Fields f{c, n, 0, "Chunk Index"};
        IndexedChunk ic;
        ic.block.chunk = true;
        ic.block.start = f.u64();
        ic.block.end = f.u64();
        ic.block.offset = f.u64();
        ic.block.length = f.u64();
        Fields offsets = f.block();
        while (!offsets.done()) {
          const std::uint16_t ch = offsets.u16();
          ic.messageIndex[ch] = offsets.u64();
          ic.block.channels.insert(ch);
        }
        if (!f.done()) {  // the sizes: a hint for the reader's buffers (the chunk's own header rules)
          f.u64();        // message_index_length
          f.str();        // compression
          f.u64();        // compressed_size
          ic.block.uncompressedSize = f.u64();
        }
        if (ic.block.offset < 8 || ic.block.offset > fileSize || ic.block.length > fileSize - ic.block.offset ||
            ic.block.length < kRecordHeader)
          fail("Chunk Index points at bytes " + std::to_string(ic.block.offset) + "+" + std::to_string(ic.block.length) +
               " outside the file");
        chunks.push_back(std::move(ic));
      } else if (op == OpStatistics) {
        Fields f{c, n, 0, "Statistics"};
        haveStats = true;
        statsMessages = f.u64();
        f.u16();  // schema_count
        f.u32();  // channel_count
        f.u32();  // attachment_count
        f.u32();  // metadata_count
        f.u32();  // chunk_count
        f.u64();  // message_start_time
        f.u64();  // message_end_time
        Fields m = f.block();
        while (!m.done()) {
          const std::uint16_t ch = m.u16();
          statsCounts[ch] = m.u64();
        }
      }
      pos += kRecordHeader + n;
    }
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.rfind(path + ": ", 0) == 0) throw;
    fail("summary: " + what);
  }
  // Without chunk indexes the messages are not indexed (unless there are none at all).
  if (chunks.empty() && !(haveStats && statsMessages == 0)) return false;

  if (!statsCounts.empty()) {
    counts = statsCounts;
  } else {
    // Count from the Message Index records (each entry: log_time + offset, 16 bytes).
    for (const IndexedChunk& ic : chunks) {
      if (ic.messageIndex.empty()) return false;  // not countable without reading: scan instead
      for (const auto& [ch, off] : ic.messageIndex) {
        std::uint8_t head[kRecordHeader + 2 + 4];
        if (off > fileSize || sizeof head > fileSize - off) fail("Message Index offset " + std::to_string(off) + " lies outside the file");
        file.read(off, sizeof head, head);
        std::uint16_t id;
        std::uint32_t bytes;
        std::memcpy(&id, head + kRecordHeader, 2);
        std::memcpy(&bytes, head + kRecordHeader + 2, 4);
        if (head[0] != OpMessageIndex || id != ch) fail("no Message Index record at byte " + std::to_string(off));
        counts[ch] += bytes / 16;
      }
    }
  }
  for (IndexedChunk& ic : chunks) blocks.push_back(std::move(ic.block));
  indexed = true;
  return true;
}

void McapReader::Impl::readChunk(const RandomAccessFile& file, const Block& b, std::vector<std::uint8_t>& records,
                                 std::vector<std::uint8_t>& scratch) const {
  file.read(b.offset, std::size_t(b.length), scratch);
  const std::string where = "chunk at byte " + std::to_string(b.offset);
  if (scratch[0] != OpChunk) fail(where + ": found a " + opName(scratch[0]) + " record, not a Chunk");
  const std::uint64_t len = le64(&scratch[1]);
  if (len != b.length - kRecordHeader) fail(where + ": record length " + std::to_string(len) + " differs from its index");
  ChunkHeader h;
  try {
    h = parseChunkHeader(&scratch[kRecordHeader], std::size_t(len));
    decompressChunk(h.compression, &scratch[kRecordHeader + h.recordsOffset], std::size_t(h.recordsSize),
                    h.uncompressedSize, records);
  } catch (const std::runtime_error& e) {
    fail(where + ": " + e.what());
  }
  if (h.crc != 0) {
    const std::uint32_t crc = crcOf(0, records.data(), records.size());
    if (crc != h.crc)
      fail(where + ": CRC mismatch (uncompressed_crc " + std::to_string(h.crc) + ", records give " + std::to_string(crc) +
           "): the chunk is damaged");
  }
}

void McapReader::Impl::scan(const RandomAccessFile& file) {
  std::uint64_t pos = 8;
  std::uint32_t crc = crcOf(0, kMagic, 8);
  bool ended = false;    // Data End or Footer seen
  bool damaged = false;  // a chunk was skipped
  std::vector<std::uint8_t> content, records;
  std::string cut;
  while (pos < fileSize) {
    if (fileSize - pos < kRecordHeader) {
      cut = "the last " + std::to_string(fileSize - pos) + " bytes (part of a record header) were dropped";
      break;
    }
    std::uint8_t head[kRecordHeader];
    file.read(pos, kRecordHeader, head);
    const std::uint8_t op = head[0];
    const std::uint64_t len = le64(head + 1);
    if (op == 0) fail("invalid record opcode 0 at byte " + std::to_string(pos));
    if (len > fileSize - pos - kRecordHeader) {
      cut = "an incomplete " + std::string(opName(op)) + " record at byte " + std::to_string(pos) + " (" +
            std::to_string(fileSize - pos) + " of " + std::to_string(len + kRecordHeader) + " bytes) was dropped";
      break;
    }
    if (op == OpFooter) {
      ended = true;
      break;
    }
    // Record contents are read in full only where they are parsed; others are skipped
    // unless the Data End CRC may need them (a CRC over the data section needs every byte).
    const bool parse = op == OpSchema || op == OpChannel || op == OpMessage;
    if (op == OpDataEnd) {
      file.read(pos + kRecordHeader, std::size_t(std::min<std::uint64_t>(len, 4)), content);
      std::uint32_t stored = 0;
      if (content.size() == 4) std::memcpy(&stored, content.data(), 4);
      if (stored != 0 && stored != crc && !damaged)
        fail("data section CRC mismatch (Data End says " + std::to_string(stored) + ", bytes 0-" + std::to_string(pos) +
             " give " + std::to_string(crc) + ")");
      ended = true;
      break;
    }
    crc = crcOf(crc, head, kRecordHeader);
    Block chunk;
    if (op == OpChunk) {
      chunk.chunk = true;
      chunk.offset = pos;
      chunk.length = kRecordHeader + len;
      try {
        readChunk(file, chunk, records, content);  // content = the whole record
        chunk.uncompressedSize = records.size();
      } catch (const std::runtime_error& e) {
        // A damaged chunk: skipped, and the data section's CRC (which it spoils) not checked.
        std::string what = e.what();
        if (what.rfind(path + ": ", 0) == 0) what.erase(0, path.size() + 2);
        const std::string head = "chunk at byte " + std::to_string(pos);
        if (what.rfind(head + ": ", 0) == 0) what.insert(head.size(), " (topics unknown: the log has no index)");
        warnings.push_back(what + "; its messages are skipped, the rest of the log is read");
        damaged = true;
        pos += kRecordHeader + len;
        continue;
      }
      crc = crcOf(crc, content.data() + kRecordHeader, std::size_t(len));
    } else if (parse) {
      file.read(pos + kRecordHeader, std::size_t(len), content);
      crc = crcOf(crc, content.data(), content.size());
    } else {
      // Skipped record: CRC it in bounded pieces.
      std::uint64_t done = 0;
      std::vector<std::uint8_t> piece;
      while (done < len) {
        const std::size_t step = std::size_t(std::min<std::uint64_t>(len - done, 1u << 20));
        file.read(pos + kRecordHeader + done, step, piece);
        crc = crcOf(crc, piece.data(), step);
        done += step;
      }
    }
    try {
      if (op == OpSchema) addSchema(parseSchema(content.data(), content.size()));
      else if (op == OpChannel) addChannel(parseChannel(content.data(), content.size()));
      else if (op == OpMessage) {
        Fields f{content.data(), content.size(), 0, "Message"};
        const std::uint16_t ch = f.u16();
        f.u32();
        const std::uint64_t t = f.u64();
        f.u64();
        Block b;
        b.offset = pos;
        b.length = kRecordHeader + len;
        b.start = b.end = t;
        b.channels.insert(ch);
        blocks.push_back(b);
        ++counts[ch];
      } else if (op == OpChunk) {
        Block& b = chunk;
        bool any = false;
        forEachRecord(records, [&](std::uint8_t rop, const std::uint8_t* c, std::size_t n, std::size_t) {
          if (rop == OpSchema) addSchema(parseSchema(c, n));
          else if (rop == OpChannel) addChannel(parseChannel(c, n));
          else if (rop == OpMessage) {
            Fields f{c, n, 0, "Message"};
            const std::uint16_t ch = f.u16();
            f.u32();
            const std::uint64_t t = f.u64();
            f.u64();
            b.start = any ? std::min(b.start, t) : t;
            b.end = any ? std::max(b.end, t) : t;
            any = true;
            b.channels.insert(ch);
            ++counts[ch];
          }
        });
        if (any) blocks.push_back(b);
      }
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      if (what.rfind(path + ": ", 0) == 0) throw;
      fail(std::string(opName(op)) + " record at byte " + std::to_string(pos) + ": " + what);
    }
    pos += kRecordHeader + len;
  }
  std::uint64_t messages = 0;
  for (const auto& [ch, n] : counts) messages += n;
  if (!cut.empty())
    warnings.push_back("log cut short at byte " + std::to_string(pos) + " of " + std::to_string(fileSize) + ": " + cut +
                       "; read " + std::to_string(messages) + " complete messages before it");
  else if (!ended)
    warnings.push_back("log cut short: no Data End or Footer after byte " + std::to_string(pos) + "; read " +
                       std::to_string(messages) + " complete messages");
}

void McapReader::Impl::finish() {
  std::stable_sort(blocks.begin(), blocks.end(), [](const Block& a, const Block& b) {
    return a.start != b.start ? a.start < b.start : a.offset < b.offset;
  });
  for (const McapChannel& c : channels) {
    if (c.schemaId != 0 && !schemas.count(c.schemaId))
      warnings.push_back("channel " + std::to_string(c.id) + " (" + c.topic + ") refers to schema " +
                         std::to_string(c.schemaId) + ", which the file does not define: its " +
                         std::to_string(counts.count(c.id) ? counts.at(c.id) : 0) + " messages are skipped");
  }
  for (const auto& [ch, n] : counts)
    if (!channelIndex.count(ch))
      warnings.push_back(std::to_string(n) + " messages on channel " + std::to_string(ch) +
                         ", which no Channel record defines, are skipped");
}

namespace {

/// Streams messages of a set of channels, merging blocks by log time.
class BlockMergeStream : public McapMessageStream {
 public:
  BlockMergeStream(std::shared_ptr<const McapReader::Impl> impl, std::set<std::uint16_t> wanted, bool readAhead)
      : impl_(std::move(impl)), file_(impl_->path), wanted_(std::move(wanted)), readAhead_(readAhead) {
    if (file_.size() != impl_->fileSize) impl_->fail("file changed size while open");
    for (std::size_t i = 0; i < impl_->blocks.size(); ++i)
      if (wants(impl_->blocks[i])) wantedBlocks_.push_back(i);
  }

  bool next(McapMessage& out) override {
    const auto& blocks = impl_->blocks;
    while (nextBlock_ < blocks.size() && (pending_.empty() || blocks[nextBlock_].start <= pending_.top().logTime)) {
      load(blocks[nextBlock_]);
      ++nextBlock_;
    }
    if (pending_.empty()) return false;
    const Pending p = pending_.top();
    pending_.pop();
    current_ = p.buffer;  // keeps the bytes alive until the next call
    out.channelId = p.channel;
    out.sequence = p.sequence;
    out.logTime = p.logTime;
    out.publishTime = p.publishTime;
    out.data = current_->data() + p.offset;
    out.size = p.size;
    return true;
  }

 private:
  using Buffer = OrderedPrefetch::Buffer;
  struct Pending {
    std::uint64_t logTime, publishTime;
    std::uint64_t fileOffset;  // of the block: file order among equal times
    std::size_t order;
    std::uint16_t channel;
    std::uint32_t sequence;
    std::shared_ptr<const Buffer> buffer;
    std::size_t offset, size;
    bool operator>(const Pending& o) const {
      if (logTime != o.logTime) return logTime > o.logTime;
      if (fileOffset != o.fileOffset) return fileOffset > o.fileOffset;
      return order > o.order;
    }
  };

  bool wants(const Block& b) const {
    if (b.channels.empty()) return true;
    for (std::uint16_t c : b.channels)
      if (wanted_.count(c)) return true;
    return false;
  }

  void pushMessage(const std::shared_ptr<const Buffer>& buf, const std::uint8_t* c, std::size_t n,
                   std::uint64_t fileOffset, std::size_t order) {
    Fields f{c, n, 0, "Message"};
    Pending p;
    p.channel = f.u16();
    if (!wanted_.count(p.channel)) return;
    p.sequence = f.u32();
    p.logTime = f.u64();
    p.publishTime = f.u64();
    p.fileOffset = fileOffset;
    p.order = order;
    p.buffer = buf;
    p.offset = std::size_t(c - buf->data()) + f.pos;
    p.size = n - f.pos;
    pending_.push(std::move(p));
  }

  /// Block `index`'s bytes: a chunk's records decompressed and checked (or the same chunk
  /// read a moment ago), or a lone Message record. Called from the prefetch workers too.
  std::shared_ptr<const Buffer> readBlock(std::size_t index, const std::shared_ptr<Buffer>& out, Buffer& scratch) const {
    const Block& b = impl_->blocks[index];
    if (b.chunk) {
      std::lock_guard<std::mutex> lock(impl_->recentMutex);
      for (const auto& [i, bytes] : impl_->recent)
        if (i == index) return bytes;
    }
    try {
      if (b.chunk) {
        impl_->readChunk(file_, b, *out, scratch);
      } else {
        file_.read(b.offset, std::size_t(b.length), *out);
        if ((*out)[0] != OpMessage) impl_->fail("no Message record at byte " + std::to_string(b.offset));
      }
    } catch (const std::runtime_error& e) {
      std::string what = e.what();
      if (what.rfind(impl_->path + ": ", 0) == 0) what.erase(0, impl_->path.size() + 2);
      if (what.rfind("chunk at byte ", 0) == 0) what.erase(0, what.find(": ") + 2);  // said below
      throw DamagedBlock(std::string(b.chunk ? "chunk" : "Message record") + " at byte " + std::to_string(b.offset) + " (" +
                         impl_->topicsOf(b) + "): " + what + "; its messages are skipped, the rest of the log is read");
    }
    if (scratch.capacity() > (std::size_t(64) << 20)) Buffer().swap(scratch);
    if (b.chunk) {
      std::lock_guard<std::mutex> lock(impl_->recentMutex);
      impl_->recent.emplace_back(index, out);
      if (impl_->recent.size() > McapReader::Impl::kRecentChunks) impl_->recent.pop_front();
    }
    return out;
  }

  /// The wanted blocks' bytes in order. Streaming, worker threads read and decompress the
  /// next few while the caller decodes the messages of this one; a Head read reads each
  /// block when it comes to it.
  std::shared_ptr<const Buffer> nextBlockBytes() {
    if (!readAhead_) return readBlock(wantedBlocks_[taken_++], impl_->buffers->take(), *impl_->buffers->take());
    if (!prefetch_) {
      const auto& blocks = impl_->blocks;
      const std::vector<std::size_t>& wanted = wantedBlocks_;
      prefetch_ = std::make_unique<OrderedPrefetch>(
          wanted.size(),
          [this](std::size_t k, const std::shared_ptr<Buffer>& out, Buffer& scratch) {
            return readBlock(wantedBlocks_[k], out, scratch);
          },
          [&blocks, &wanted](std::size_t k) {
            // What the index claims, within what decompressChunk would accept (a hint only).
            const Block& b = blocks[wanted[k]];
            if (!b.chunk) return OrderedPrefetch::Sizes{std::size_t(b.length), 0};
            const std::uint64_t claim = std::min({b.uncompressedSize, (b.length + 1) * 70000, std::uint64_t(256) << 20});
            return OrderedPrefetch::Sizes{std::size_t(claim), std::size_t(b.length)};
          },
          OrderedPrefetch::defaultWorkers(), 4, impl_->buffers);
    }
    ++taken_;
    return prefetch_->take();
  }

  void load(const Block& b) {
    if (!wants(b)) return;
    std::shared_ptr<const Buffer> buf;
    try {
      buf = nextBlockBytes();  // of b: load() sees the wanted blocks in order
    } catch (const DamagedBlock& e) {
      impl_->warnOnRead(e.what());
      return;
    }
    if (b.chunk) {
      std::size_t order = 0;
      forEachRecord(*buf, [&](std::uint8_t op, const std::uint8_t* c, std::size_t n, std::size_t) {
        if (op == OpMessage) pushMessage(buf, c, n, b.offset, order++);
      });
    } else {
      pushMessage(buf, buf->data() + kRecordHeader, buf->size() - kRecordHeader, b.offset, 0);
    }
  }

  std::shared_ptr<const McapReader::Impl> impl_;
  RandomAccessFile file_;
  std::set<std::uint16_t> wanted_;
  std::size_t nextBlock_ = 0;
  std::priority_queue<Pending, std::vector<Pending>, std::greater<Pending>> pending_;
  std::shared_ptr<const Buffer> current_;
  bool readAhead_;
  std::vector<std::size_t> wantedBlocks_;  // indices of the blocks load() reads, in order
  std::size_t taken_ = 0;                  // of wantedBlocks_
  std::unique_ptr<OrderedPrefetch> prefetch_;  // last: its workers use the members above
};

}  // namespace

McapReader::McapReader(const std::filesystem::path& file) {
  auto impl = std::make_shared<Impl>();
  impl->path = file.string();
  RandomAccessFile f(impl->path);
  impl->open(f);
  impl_ = std::move(impl);
}

McapReader::~McapReader() = default;

const std::string& McapReader::path() const { return impl_->path; }
const std::vector<McapChannel>& McapReader::channels() const { return impl_->channels; }
const McapSchema* McapReader::schemaOf(const McapChannel& channel) const {
  auto it = impl_->schemas.find(channel.schemaId);
  return it == impl_->schemas.end() ? nullptr : &it->second;
}
std::uint64_t McapReader::messageCount(std::uint16_t channelId) const {
  auto it = impl_->counts.find(channelId);
  return it == impl_->counts.end() ? 0 : it->second;
}
bool McapReader::indexed() const { return impl_->indexed; }
std::vector<std::string> McapReader::warnings() const {
  std::vector<std::string> out = impl_->warnings;
  std::lock_guard<std::mutex> lock(impl_->readWarningsMutex);
  out.insert(out.end(), impl_->readWarnings.begin(), impl_->readWarnings.end());
  return out;
}

std::unique_ptr<McapMessageStream> McapReader::messages(const std::set<std::uint16_t>& channelIds, bool readAhead) const {
  return std::make_unique<BlockMergeStream>(impl_, channelIds, readAhead);
}

}  // namespace ghostlab::io::ros2
