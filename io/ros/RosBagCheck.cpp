#include "io/ros/RosBagCheck.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include <bzlib.h>
#include <roslz4/lz4s.h>

namespace ghostlab::io {

namespace {

std::uint32_t u32Of(const std::string& v) {
  std::uint32_t x = 0;
  if (v.size() == 4) std::memcpy(&x, v.data(), 4);
  return x;
}

std::uint64_t u64Of(const std::string& v) {
  std::uint64_t x = 0;
  if (v.size() == 8) std::memcpy(&x, v.data(), 8);
  return x;
}

/// LZ4 gives at most 255 bytes for one it reads (a match's length grows by 255 a byte),
/// so a chunk claiming more than this from its data claims what the data cannot hold.
constexpr std::uint64_t kLz4MaxRatio = 255;

/// The walk of one bag (checkBagRecords). Records are u32 header length, header, u32 data
/// length, data; a header is fields of u32 length and name=value. Op codes: 0x03 bag
/// header, 0x04 index data, 0x05 chunk, 0x06 chunk info, 0x07 connection.
class BagWalk {
 public:
  BagWalk(std::FILE* f, std::string path) : f_(f), path_(std::move(path)) {}

  /// The file's records in [first, size), then where its positions point.
  void run(std::uint64_t first, std::uint64_t size) {
    walk(nullptr, first, size, 0, &recordStarts_);
    for (const auto& [at, pos] : indexPositions_)  // (0: the bag was not closed; rosbag says so)
      if (pos && !std::binary_search(recordStarts_.begin(), recordStarts_.end(), pos))
        refuse(at, "the bag header's index position " + std::to_string(pos) + " is not where a record begins");
    for (const auto& [at, pos] : chunkPositions_)
      if (!std::binary_search(chunkStarts_.begin(), chunkStarts_.end(), pos))
        refuse(at, "a chunk info's chunk position " + std::to_string(pos) + " is not where a chunk begins");
  }

 private:
  /// The last chunk: what the index records after it point into.
  struct Chunk {
    bool seen = false, walked = false;  // walked: its records are known (plain, or decompressed)
    std::uint64_t size = 0;             // its records' size, as its header says
    std::vector<std::uint64_t> starts;  // (walked) where its records begin, in order
  };

  [[noreturn]] void refuse(std::uint64_t at, const std::string& what) const {
    throw std::runtime_error(path_ + ": not a readable ROS bag (" + what + ", at byte " + std::to_string(at) + within_ + ")");
  }

  /// `n` bytes at `at` of `bytes` (a chunk's records) or, with none, of the file.
  void read(const std::string* bytes, std::uint64_t at, std::uint64_t n, std::string& out) const {
    if (bytes) {
      out = bytes->substr(std::size_t(at), std::size_t(n));
      return;
    }
    out.resize(std::size_t(n));
    if (std::fseek(f_, long(at), SEEK_SET) != 0 || std::fread(out.data(), 1, std::size_t(n), f_) != n)
      refuse(at, "the file ends inside a record");
  }

  /// The fields of a record header, or of a connection record's data (the connection
  /// header, which rosbag parses the same way).
  void forEachField(const std::string& header, std::uint64_t at,
                    const std::function<void(const std::string&, std::string)>& onField) const {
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
  }

  /// The records in [begin, end) of `bytes` (a chunk's records) or, with none, of the file;
  /// `base` is where `bytes` begin in the file (a plain chunk's), for the messages.
  void walk(const std::string* bytes, std::uint64_t begin, std::uint64_t end, std::uint64_t base,
            std::vector<std::uint64_t>* starts) {
    std::uint64_t at = begin;
    std::string buf;
    while (at < end) {
      const std::uint64_t recordAt = at;
      if (starts) starts->push_back(at);
      if (end - at < 4) refuse(base + at, "a record cut short");
      read(bytes, at, 4, buf);
      std::uint32_t hlen;
      std::memcpy(&hlen, buf.data(), 4);
      if (hlen > end - at - 4) refuse(base + at, "a record header of " + std::to_string(hlen) + " bytes, more than is left");
      std::string header;
      read(bytes, at + 4, hlen, header);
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
      read(bytes, at, 4, buf);
      std::uint32_t dlen;
      std::memcpy(&dlen, buf.data(), 4);
      if (dlen > end - at - 4) refuse(base + at, "record data of " + std::to_string(dlen) + " bytes, more than is left");
      const char code = op.size() == 1 ? op[0] : 0;
      if (code == '\x07') {  // a connection: its data is a header too
        std::string data;
        read(bytes, at + 4, dlen, data);
        forEachField(data, base + at, [](const std::string&, std::string) {});
      }
      if (!bytes) {  // (the file's own records, not a chunk's)
        if (code == '\x03') indexPositions_.emplace_back(recordAt, u64Of(indexPosField));
        if (code == '\x06') chunkPositions_.emplace_back(recordAt, u64Of(chunkPosField));
        if (code == '\x05') chunk(recordAt, at + 4, dlen, compression, u32Of(sizeField));
        if (code == '\x04') index(at, dlen, u32Of(countField));
      }
      at += 4 + std::uint64_t(dlen);
    }
  }

  /// A chunk record at `recordAt`, its data of `dlen` bytes at `dataAt`: its records walked
  /// (decompressed first, if they are), for the index records after it.
  void chunk(std::uint64_t recordAt, std::uint64_t dataAt, std::uint32_t dlen, const std::string& compression,
             std::uint32_t size) {
    chunkStarts_.push_back(recordAt);
    chunk_ = Chunk{true, false, size, {}};
    if (compression != "none" && compression != "lz4" && compression != "bz2") return;  // rosbag refuses it on read
    std::string data;
    read(nullptr, dataAt, dlen, data);
    if (compression == "none") {
      walk(&data, 0, data.size(), dataAt, &chunk_.starts);
    } else {
      const std::string records = compression == "lz4" ? lz4(recordAt, data, size) : bz2(recordAt, data, size);
      within_ = " of the " + compression + " chunk at byte " + std::to_string(recordAt) + ", decompressed";
      walk(&records, 0, records.size(), 0, &chunk_.starts);
      within_.clear();
    }
    chunk_.walked = true;
  }

  /// An index data record: (time, offset in the last chunk) each, 12 bytes.
  void index(std::uint64_t at, std::uint32_t dlen, std::uint64_t count) {
    if (!chunk_.seen) refuse(at, "an index before any chunk");
    if (count * 12 != dlen) refuse(at, "an index of " + std::to_string(count) + " entries in " + std::to_string(dlen) + " bytes");
    std::string data;
    read(nullptr, at + 4, dlen, data);
    for (std::uint64_t k = 0; k < count; ++k) {
      const std::uint32_t offset = u32Of(data.substr(std::size_t(12 * k + 8), 4));
      const bool atRecord = chunk_.walked ? std::binary_search(chunk_.starts.begin(), chunk_.starts.end(), offset)
                                          : std::uint64_t(offset) + 8 <= chunk_.size;
      if (!atRecord)
        refuse(at, "an index entry at byte " + std::to_string(offset) + " of a chunk of " + std::to_string(chunk_.size) +
                       " bytes, not at one of its records");
    }
  }

  /// An lz4 chunk's records, as rosbag's LZ4Stream decompresses them (roslz4's framing,
  /// into exactly the size the header gives, which LZ4's ratio bounds by the data's size).
  std::string lz4(std::uint64_t at, std::string& data, std::uint32_t size) const {
    if (size > kLz4MaxRatio * data.size() + 64)
      refuse(at, "an lz4 chunk of " + std::to_string(data.size()) + " bytes claiming " + std::to_string(size) +
                     " bytes of records, more than lz4 can hold in it");
    std::string out(size, '\0');
    unsigned int produced = size;
    const int r = roslz4_buffToBuffDecompress(data.data(), unsigned(data.size()), out.data(), &produced);
    if (r != ROSLZ4_OK || produced != size)
      refuse(at, "an lz4 chunk whose data does not decompress to the " + std::to_string(size) + " bytes its header gives");
    return out;
  }

  /// A bz2 chunk's records, as rosbag's BZ2Stream decompresses them (libbz2), into memory
  /// that grows with what the data yields, up to the size the header gives (bz2's ratio
  /// bounds nothing useful: a claim is believed only as far as the data bears it out).
  std::string bz2(std::uint64_t at, std::string& data, std::uint32_t size) const {
    auto bad = [&] {
      refuse(at, "a bz2 chunk whose data does not decompress to the " + std::to_string(size) + " bytes its header gives");
    };
    bz_stream s{};
    if (BZ2_bzDecompressInit(&s, 0, 0) != BZ_OK) bad();
    std::unique_ptr<bz_stream, int (*)(bz_stream*)> end(&s, &BZ2_bzDecompressEnd);
    s.next_in = data.data();
    s.avail_in = unsigned(data.size());
    std::string out;
    std::size_t produced = 0;
    char probe;  // one byte past the size: data that yields more is refused, like rosbag's BZ_OUTBUFF_FULL
    for (;;) {
      if (produced == out.size() && out.size() < size)
        out.resize(std::min<std::size_t>(size, std::max<std::size_t>(std::size_t(1) << 20, 2 * out.size())));
      const bool full = produced == size;
      s.next_out = full ? &probe : out.data() + produced;
      s.avail_out = full ? 1 : unsigned(out.size() - produced);
      const unsigned inBefore = s.avail_in, outBefore = s.avail_out;
      const int r = BZ2_bzDecompress(&s);
      if (full && s.avail_out != outBefore) bad();
      if (!full) produced = out.size() - s.avail_out;
      if (r == BZ_STREAM_END) break;
      if (r != BZ_OK || (s.avail_in == inBefore && s.avail_out == outBefore)) bad();  // broken, or its data ends first
    }
    if (produced != size) bad();
    return out;
  }

  std::FILE* f_;
  std::string path_;
  std::string within_;  // where `at` counts from, when not the file: a compressed chunk's records
  Chunk chunk_;
  // Where rosbag's open jumps to: the bag header's index_pos (the connection and chunk info
  // records, read from there on) and each chunk info's chunk_pos, checked against where
  // the file's records and chunks begin once all are walked.
  std::vector<std::uint64_t> recordStarts_, chunkStarts_;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> indexPositions_, chunkPositions_;  // (where it is said, position)
};

}  // namespace

void checkBagRecords(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) return;  // rosbag's open says why
  // The version line "#ROS<name> V<major>.<minor>" exactly as rosbag reads it: a bag of
  // another version, or none, is left for rosbag's open to refuse. rosbag reads it with
  // fgets into 1024 bytes (ChunkedFile::getline), so the line runs through the first '\n' or
  // for 1023 bytes, whichever ends first, is parsed as a C string, and the records begin
  // where it stops. Two fuzz findings came from walking other records than rosbag then reads:
  // a damaged newline (this walk skipped a file not beginning "#ROSBAG V2.0\n"), and a newline
  // more than 1023 bytes on (this walk began after it; rosbag read a 539 MB header first).
  char line[1024];
  if (!std::fgets(line, sizeof line, f.get())) return;
  char name[100];
  int major = 0, minor = 0;
  if (std::sscanf(line, "#ROS%99s V%d.%d", name, &major, &minor) != 3 || major * 100 + minor != 200) return;
  const std::uint64_t first = std::uint64_t(std::ftell(f.get()));
  std::fseek(f.get(), 0, SEEK_END);
  const std::uint64_t size = std::uint64_t(std::ftell(f.get()));
  BagWalk(f.get(), path).run(first, size);
}

}  // namespace ghostlab::io
