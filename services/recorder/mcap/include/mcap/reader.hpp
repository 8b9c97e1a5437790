#pragma once
// Reads an MCAP file: every record of the data section in file order (decompressing chunks and
// checking their CRCs), and, for a finished file, the Summary section, which it checks against
// what the data section holds (chunk and message-index offsets, statistics, data and summary
// CRCs). Damage of any kind (truncation, flipped bytes) gives a FormatError naming the record
// and offset; it never reads out of bounds and never allocates more than the file justifies.

#include "mcap/records.hpp"

#include <string>
#include <vector>

namespace flight::mcap {

struct ChunkRecord {
  ChunkIndex index;                          // as found in the data section
  std::uint32_t uncompressed_crc = 0;
  std::vector<std::uint8_t> records;         // decompressed
  std::vector<MessageIndex> message_indexes;  // the records that follow the chunk
};

struct Recording {
  std::string header_profile, header_library;
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  std::vector<Message> messages;      // in file order
  std::vector<ChunkRecord> chunks;    // in file order
  // Summary section (finished files only).
  bool finished = false;
  Statistics statistics;
  std::vector<ChunkIndex> chunk_indexes;
  std::vector<SummaryOffset> summary_offsets;
  std::vector<Schema> summary_schemas;
  std::vector<Channel> summary_channels;

  const Channel* channel(std::uint16_t id) const;
  const Schema* schema(std::uint16_t id) const;
};

// Reads and checks a finished file; throws FormatError on anything wrong or missing.
Recording read_file(const std::string& path);
Recording read_bytes(const std::vector<std::uint8_t>& bytes);

// Reads what can be trusted of a damaged or unfinished file: the schemas, channels and the
// messages of every complete chunk with a good CRC, up to the first damage. why_stopped says
// what ended the scan ("" if the file is finished and sound).
struct Salvage {
  Recording recording;
  std::string why_stopped;
};
Salvage salvage_bytes(const std::vector<std::uint8_t>& bytes);

// Rewrites in_path (e.g. cut short by SIGKILL) into a valid file at out_path holding every
// message of its complete chunks, with their channels, sequences and times. Returns the salvage.
Salvage recover(const std::string& in_path, const std::string& out_path);

std::vector<std::uint8_t> read_whole_file(const std::string& path);

}  // namespace flight::mcap
