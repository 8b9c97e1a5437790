#pragma once
// The records of the MCAP format (https://mcap.dev/spec, major version 0) that the recorder
// writes and reads. Every integer is little endian; strings are a uint32 byte length and
// UTF-8 bytes; maps are a uint32 byte length and key-value pairs. No DDS in here: this is
// the file format only, so tests and tools link it without a bus.

#include <array>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace flight::mcap {

// 0x89 "MCAP" '0' "\r\n": at the start and at the end of every file.
inline constexpr std::array<std::uint8_t, 8> magic{0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum class Opcode : std::uint8_t {
  header = 0x01,
  footer = 0x02,
  schema = 0x03,
  channel = 0x04,
  message = 0x05,
  chunk = 0x06,
  message_index = 0x07,
  chunk_index = 0x08,
  attachment = 0x09,
  attachment_index = 0x0A,
  statistics = 0x0B,
  metadata = 0x0C,
  metadata_index = 0x0D,
  summary_offset = 0x0E,
  data_end = 0x0F,
};

// A file that is not a well-formed MCAP file; what() names the record and the byte offset.
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Schema {
  std::uint16_t id = 0;  // 0 is reserved by the spec ("no schema")
  std::string name;      // e.g. "flight::VehicleState"
  std::string encoding;  // e.g. "omgidl"
  std::string data;      // e.g. the IDL text
  bool operator==(const Schema&) const = default;
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  // e.g. "cdr"
  std::map<std::string, std::string> metadata;
  bool operator==(const Channel&) const = default;
};

struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;      // [ns] when the recorder received it
  std::uint64_t publish_time = 0;  // [ns] when the publisher wrote it
  std::vector<std::uint8_t> data;  // the serialized bytes, untouched
  bool operator==(const Message&) const = default;
};

struct MessageIndexEntry {
  std::uint64_t log_time = 0;  // [ns]
  std::uint64_t offset = 0;    // [bytes] into the chunk's uncompressed records
};

struct MessageIndex {
  std::uint64_t file_offset = 0;  // [bytes] where the record starts (its opcode)
  std::uint16_t channel_id = 0;
  std::vector<MessageIndexEntry> entries;
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0;    // [ns]
  std::uint64_t message_end_time = 0;      // [ns]
  std::uint64_t chunk_start_offset = 0;    // [bytes] file offset of the chunk record's opcode
  std::uint64_t chunk_length = 0;          // [bytes] the whole chunk record
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  // channel -> file offset
  std::uint64_t message_index_length = 0;  // [bytes] all message index records of the chunk
  std::string compression;
  std::uint64_t compressed_size = 0;       // [bytes] of the records field
  std::uint64_t uncompressed_size = 0;     // [bytes]
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;  // [ns]
  std::uint64_t message_end_time = 0;    // [ns]
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct SummaryOffset {
  Opcode group_opcode{};
  std::uint64_t group_start = 0;   // [bytes] file offset
  std::uint64_t group_length = 0;  // [bytes]
};

// CRC-32 (ISO-HDLC, the one of zlib and of the spec) of bytes, continuing from crc.
std::uint32_t crc32(const std::uint8_t* bytes, std::size_t size, std::uint32_t crc = 0);

}  // namespace flight::mcap
