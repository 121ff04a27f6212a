#pragma once
// Writes an MCAP file (mcap.dev/spec, major version 0) from the specification: a Header
// (profile "ros2"), Schema and Channel records in the data section, messages in zstd chunks
// (each followed by its Message Index records; point-cloud channels in chunks of their own), Data End with the data-section CRC, and a
// summary (schemas, channels, statistics, chunk indexes) with Summary Offset records and the
// summary CRC, so indexed readers (Foxglove, `ros2 bag`, @mcap/core) seek straight to a time.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ghostlab::io::ros2 {

class McapWriter {
 public:
  /// `sink` receives the file's bytes in order. Chunks hold about `chunkSize` bytes of
  /// records before they are compressed (zstd at `zstdLevel`; 0 = uncompressed chunks).
  explicit McapWriter(std::function<void(const std::uint8_t*, std::size_t)> sink,
                      std::size_t chunkSize = std::size_t(4) << 20, int zstdLevel = 3);
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  std::uint16_t addSchema(const std::string& name, const std::string& encoding, const std::string& data);
  /// `bulk` channels (point clouds) get chunks of their own, so a reader after the small
  /// messages (poses, tf) skips the clouds' chunks by the chunk index.
  std::uint16_t addChannel(const std::string& topic, std::uint16_t schemaId, const std::string& messageEncoding,
                           bool bulk = false);
  void addMessage(std::uint16_t channelId, std::uint64_t logTime, std::uint64_t publishTime, const std::uint8_t* data,
                  std::size_t size);
  /// Flushes the open chunk and writes Data End, the summary and the footer. Once only.
  void finish();

 private:
  struct ChunkIndex {
    std::uint64_t start, end, offset, length, indexLength, compressedSize, uncompressedSize;
    std::map<std::uint16_t, std::uint64_t> indexOffsets;
    std::string compression;
  };
  struct OpenChunk {
    std::vector<std::uint8_t> records;
    std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index;  // log time, offset
    std::uint64_t start = 0, end = 0;
  };
  void emit(const std::vector<std::uint8_t>& bytes);
  void flushChunk(OpenChunk& c);

  std::function<void(const std::uint8_t*, std::size_t)> sink_;
  std::size_t chunkSize_;
  int zstdLevel_;
  std::uint64_t position_ = 0;
  std::uint32_t dataCrc_ = 0;
  bool finished_ = false;
  std::vector<std::vector<std::uint8_t>> schemaRecords_, channelRecords_;
  std::vector<ChunkIndex> chunkIndexes_;
  OpenChunk chunks_[2];              // small messages, bulk channels
  std::map<std::uint16_t, int> group_;  // channel -> index in chunks_
  // Statistics.
  std::uint64_t messages_ = 0, start_ = 0, end_ = 0;
  std::map<std::uint16_t, std::uint64_t> perChannel_;
};

}  // namespace ghostlab::io::ros2
