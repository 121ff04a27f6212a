#pragma once
// Reads an MCAP file (https://mcap.dev/spec, major version 0), written from the
// specification: no MCAP library is packaged for Debian 12.
//
// Opening uses the summary section (Schema, Channel, Chunk Index, Statistics records) when
// the footer points at one and it indexes the messages; otherwise (no summary, no chunk
// index, a file cut short) the data section is scanned record by record, one chunk in memory
// at a time. Either way messages then stream in log-time order: chunks are loaded only when
// their earliest message is due, so only chunks that overlap in time are held together.
// Every length is checked against the file's real size before anything is allocated.
// CRCs are checked where the file gives them (chunk uncompressed_crc; the summary CRC; the
// data-section CRC of Data End when the data section is scanned). A damaged chunk (CRC,
// decompression, an index that points elsewhere) is skipped with a warning; the rest reads.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace ghostlab::io::ros2 {

struct McapSchema {
  std::uint16_t id = 0;
  std::string name, encoding, data;
};

struct McapChannel {
  std::uint16_t id = 0, schemaId = 0;
  std::string topic, messageEncoding;
};

/// One Message record. `data` points into a buffer the stream owns until its next call.
struct McapMessage {
  std::uint16_t channelId = 0;
  std::uint32_t sequence = 0;
  std::uint64_t logTime = 0, publishTime = 0;  // ns
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

class McapMessageStream {
 public:
  virtual ~McapMessageStream() = default;
  /// The next message in log-time order (file order among equal times); false at the end.
  /// Throws std::runtime_error "<file>: <problem>" for a damaged chunk.
  virtual bool next(McapMessage& out) = 0;
};

class McapReader {
 public:
  /// Opens and indexes the file. Throws std::runtime_error "<file>: <problem>" when it is not
  /// an MCAP file or is damaged before its first message.
  explicit McapReader(const std::filesystem::path& file);
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  const std::string& path() const;
  /// Channels in the order the file lists them (the summary's, or first appearance).
  const std::vector<McapChannel>& channels() const;
  /// The schema of a channel, nullptr for none (schema id 0 or undefined).
  const McapSchema* schemaOf(const McapChannel& channel) const;
  std::uint64_t messageCount(std::uint16_t channelId) const;
  /// True when opened from the summary's indexes, false when the data section was scanned.
  bool indexed() const;
  /// Notes about the file as a whole (cut short, channels without a schema, ...).
  std::vector<std::string> warnings() const;
  /// Messages on `channelIds`, in log-time order. Each stream has its own file handle.
  /// `readAhead`: from the second block on, worker threads read and decompress the next few
  /// blocks while the caller handles this one (off for a caller after the first few messages).
  std::unique_ptr<McapMessageStream> messages(const std::set<std::uint16_t>& channelIds, bool readAhead = true) const;

  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace ghostlab::io::ros2
