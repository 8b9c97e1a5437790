#pragma once
// Writes an MCAP file as messages arrive: magic and Header, Schema and Channel records in the
// data section (before any message that uses them), Messages gathered into zstd-compressed
// Chunks each followed by its MessageIndex records; close() adds DataEnd, the Summary section
// (Schemas, Channels, Statistics, ChunkIndexes), SummaryOffsets, Footer and the closing magic.
//
// Durability: every finished chunk goes straight to the file and is flushed, so a process
// killed with SIGKILL loses at most the open chunk; `recover` (reader.hpp) rewrites such a
// file into a valid one.

#include "mcap/records.hpp"

#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace flight::mcap {

struct WriterOptions {
  std::size_t chunk_bytes = 1 << 20;  // [bytes] uncompressed chunk size at which it is written
  std::size_t chunk_messages = 0;     // [-] messages at which a chunk is written (0 = no limit)
  int zstd_level = 3;                 // [-] 1 fast .. 19 small
  std::string profile;                // Header.profile ("" for a generic file)
  std::string library = "flight-recorder";
};

class Writer {
 public:
  // Creates (truncates) path and writes magic and Header; throws std::runtime_error.
  Writer(const std::string& path, WriterOptions options = {});
  ~Writer();  // closes if still open, swallowing errors (call close() to see them)
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Ids are the caller's: schema ids are >= 1, each id once.
  void add_schema(const Schema& schema);
  void add_channel(const Channel& channel);  // its schema must have been added
  void write(const Message& message);        // its channel must have been added
  // Writes the open chunk now (and flushes the file).
  void flush_chunk();
  // Finishes the file. Afterwards nothing may be written.
  void close();

  const std::string& path() const { return path_; }
  std::uint64_t messages_written() const { return statistics_.message_count; }

 private:
  void write_bytes(std::span<const std::uint8_t> bytes);
  void write_record(Opcode opcode, std::span<const std::uint8_t> content);
  std::vector<std::uint8_t> summary_records(std::vector<SummaryOffset>& groups, std::uint64_t start);

  std::string path_;
  WriterOptions options_;
  std::FILE* file_ = nullptr;
  std::uint64_t position_ = 0;       // [bytes] written so far
  std::uint32_t data_crc_ = 0;       // CRC of every byte written before DataEnd
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  Statistics statistics_;

  // The open chunk: its uncompressed records and, per channel, where its messages start.
  std::vector<std::uint8_t> chunk_records_;
  std::map<std::uint16_t, std::vector<MessageIndexEntry>> chunk_message_index_;
  std::size_t chunk_message_count_ = 0;
  std::uint64_t chunk_start_time_ = 0, chunk_end_time_ = 0;  // [ns]
};

}  // namespace flight::mcap
