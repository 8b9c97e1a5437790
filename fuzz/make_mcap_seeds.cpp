// Writes the seed recordings of the MCAP fuzzer into a folder (deploy/fuzz.sh, once):
//  - files of the project's Writer: small, several chunks and channels, empty, unfinished
//    (cut where a SIGKILL would leave it);
//  - one "transparent" file built here by hand, with an uncompressed chunk, all CRCs 0 (the
//    spec's "not computed") and an attachment: the Writer always compresses and checksums, so
//    without it a mutation would almost never get past a CRC or zstd into the record parsers.
// Every seed is checked against the reader: finished ones must read, the unfinished must salvage.
#include "mcap/reader.hpp"
#include "mcap/writer.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace {

using namespace flight::mcap;
namespace fs = std::filesystem;

const Schema state_schema{1, "flight::VehicleState", "omgidl", "struct VehicleState { double time; };"};
const Schema command_schema{2, "flight::RotorCommand", "omgidl", "struct RotorCommand { double speed[8]; };"};
const Channel state_channel{1, 1, "VehicleState", "cdr", {{"qos_profile", "step_stream"}}};
const Channel command_channel{2, 2, "RotorCommand", "cdr", {{"qos_profile", "step_stream"}}};

Message message(std::uint16_t channel, std::uint32_t sequence, std::size_t payload_bytes) {
  Message m;
  m.channel_id = channel;
  m.sequence = sequence;
  m.log_time = 1'000'000ull * (sequence + 1);  // [ns]
  m.publish_time = m.log_time - 10;            // [ns]
  for (std::size_t i = 0; i < payload_bytes; ++i) m.data.push_back(static_cast<std::uint8_t>(sequence * 7 + i));
  return m;
}

void write_with_writer(const fs::path& path, std::size_t chunk_messages, int messages, bool two_channels) {
  WriterOptions options;
  options.chunk_messages = chunk_messages;
  Writer writer(path.string(), options);
  writer.add_schema(state_schema);
  writer.add_channel(state_channel);
  if (two_channels) {
    writer.add_schema(command_schema);
    writer.add_channel(command_channel);
  }
  for (int i = 0; i < messages; ++i)
    writer.write(message(two_channels && i % 2 ? 2 : 1, static_cast<std::uint32_t>(i), 12));
  writer.close();
}

// A recorder killed after its second chunk: the file as it is on disk before close().
void write_unfinished(const fs::path& path) {
  const fs::path scratch = path.string() + ".open";
  {
    WriterOptions options;
    options.chunk_messages = 2;
    Writer writer(scratch.string(), options);
    writer.add_schema(state_schema);
    writer.add_channel(state_channel);
    for (std::uint32_t i = 0; i < 5; ++i) writer.write(message(1, i, 8));
    fs::copy_file(scratch, path, fs::copy_options::overwrite_existing);  // 2 chunks on disk, 1 open
  }
  fs::remove(scratch);
}

// Little-endian encoding of the spec's fields, for the hand-made file only.
struct Bytes {
  std::vector<std::uint8_t> out;
  template <class T>
  Bytes& uint(T value) {
    for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
    return *this;
  }
  Bytes& text(const std::string& s) {
    uint<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    out.insert(out.end(), s.begin(), s.end());
    return *this;
  }
  Bytes& raw(const std::vector<std::uint8_t>& b) {
    out.insert(out.end(), b.begin(), b.end());
    return *this;
  }
  Bytes& record(Opcode op, const Bytes& content) {
    uint<std::uint8_t>(static_cast<std::uint8_t>(op)).uint<std::uint64_t>(content.out.size()).raw(content.out);
    return *this;
  }
};

Bytes schema_content(const Schema& s) {
  Bytes b;
  b.uint<std::uint16_t>(s.id).text(s.name).text(s.encoding).text(s.data);
  return b;
}

Bytes channel_content(const Channel& c) {
  Bytes metadata;
  for (const auto& [key, value] : c.metadata) metadata.text(key).text(value);
  Bytes b;
  b.uint<std::uint16_t>(c.id).uint<std::uint16_t>(c.schema_id).text(c.topic).text(c.message_encoding);
  b.uint<std::uint32_t>(static_cast<std::uint32_t>(metadata.out.size())).raw(metadata.out);
  return b;
}

Bytes message_content(const Message& m) {
  Bytes b;
  b.uint<std::uint16_t>(m.channel_id).uint<std::uint32_t>(m.sequence).uint<std::uint64_t>(m.log_time);
  b.uint<std::uint64_t>(m.publish_time).raw(m.data);
  return b;
}

// magic, Header, Schema, Channel, a loose Message, an Attachment, one uncompressed Chunk of two
// messages with its MessageIndex, DataEnd; Summary: Schema, Channel, ChunkIndex, Statistics;
// a SummaryOffset; Footer; magic. Every CRC is 0.
std::vector<std::uint8_t> transparent_file() {
  Bytes file;
  file.raw({magic.begin(), magic.end()});
  file.record(Opcode::header, Bytes().text("").text("fuzz seed"));
  file.record(Opcode::schema, schema_content(state_schema));
  file.record(Opcode::channel, channel_content(state_channel));
  file.record(Opcode::message, message_content(message(1, 0, 4)));
  Bytes attachment;
  attachment.uint<std::uint64_t>(5).uint<std::uint64_t>(6).text("note.txt").text("text/plain");
  attachment.uint<std::uint64_t>(2).raw({'h', 'i'}).uint<std::uint32_t>(0);
  file.record(Opcode::attachment, attachment);

  Bytes records;
  std::vector<std::uint64_t> message_offsets;  // [bytes] into the chunk's records
  for (std::uint32_t sequence = 1; sequence <= 2; ++sequence) {
    message_offsets.push_back(records.out.size());
    records.record(Opcode::message, message_content(message(1, sequence, 4)));
  }
  const std::uint64_t chunk_start = file.out.size();
  Bytes chunk;
  chunk.uint<std::uint64_t>(message(1, 1, 0).log_time).uint<std::uint64_t>(message(1, 2, 0).log_time);
  chunk.uint<std::uint64_t>(records.out.size()).uint<std::uint32_t>(0).text("");
  chunk.uint<std::uint64_t>(records.out.size()).raw(records.out);
  file.record(Opcode::chunk, chunk);
  const std::uint64_t chunk_length = file.out.size() - chunk_start;

  const std::uint64_t index_start = file.out.size();
  Bytes entries;
  for (std::uint32_t i = 0; i < 2; ++i)
    entries.uint<std::uint64_t>(message(1, i + 1, 0).log_time).uint<std::uint64_t>(message_offsets[i]);
  Bytes index;
  index.uint<std::uint16_t>(1).uint<std::uint32_t>(static_cast<std::uint32_t>(entries.out.size())).raw(entries.out);
  file.record(Opcode::message_index, index);
  const std::uint64_t index_length = file.out.size() - index_start;
  file.record(Opcode::data_end, Bytes().uint<std::uint32_t>(0));

  const std::uint64_t summary_start = file.out.size();
  file.record(Opcode::schema, schema_content(state_schema));
  file.record(Opcode::channel, channel_content(state_channel));
  Bytes chunk_index;
  chunk_index.uint<std::uint64_t>(message(1, 1, 0).log_time).uint<std::uint64_t>(message(1, 2, 0).log_time);
  chunk_index.uint<std::uint64_t>(chunk_start).uint<std::uint64_t>(chunk_length);
  chunk_index.uint<std::uint32_t>(2 + 8).uint<std::uint16_t>(1).uint<std::uint64_t>(index_start);
  chunk_index.uint<std::uint64_t>(index_length).text("");
  chunk_index.uint<std::uint64_t>(records.out.size()).uint<std::uint64_t>(records.out.size());
  const std::uint64_t chunk_index_start = file.out.size();
  file.record(Opcode::chunk_index, chunk_index);
  const std::uint64_t chunk_index_length = file.out.size() - chunk_index_start;
  Bytes statistics;
  statistics.uint<std::uint64_t>(3).uint<std::uint16_t>(1).uint<std::uint32_t>(1).uint<std::uint32_t>(1);
  statistics.uint<std::uint32_t>(0).uint<std::uint32_t>(1);
  statistics.uint<std::uint64_t>(message(1, 0, 0).log_time).uint<std::uint64_t>(message(1, 2, 0).log_time);
  statistics.uint<std::uint32_t>(2 + 8).uint<std::uint16_t>(1).uint<std::uint64_t>(3);
  file.record(Opcode::statistics, statistics);

  const std::uint64_t offsets_start = file.out.size();
  Bytes offset;
  offset.uint<std::uint8_t>(static_cast<std::uint8_t>(Opcode::chunk_index));
  offset.uint<std::uint64_t>(chunk_index_start).uint<std::uint64_t>(chunk_index_length);
  file.record(Opcode::summary_offset, offset);
  file.record(Opcode::footer,
              Bytes().uint<std::uint64_t>(summary_start).uint<std::uint64_t>(offsets_start).uint<std::uint32_t>(0));
  file.raw({magic.begin(), magic.end()});
  return file.out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_mcap_seeds FOLDER\n";
    return 2;
  }
  const fs::path folder = argv[1];
  fs::create_directories(folder);
  try {
    write_with_writer(folder / "seed_small.mcap", 0, 3, false);
    write_with_writer(folder / "seed_chunks.mcap", 2, 7, true);
    write_with_writer(folder / "seed_empty.mcap", 0, 0, false);
    write_unfinished(folder / "seed_unfinished.mcap");
    const std::vector<std::uint8_t> transparent = transparent_file();
    std::ofstream(folder / "seed_transparent.mcap", std::ios::binary)
        .write(reinterpret_cast<const char*>(transparent.data()), static_cast<std::streamsize>(transparent.size()));

    for (const char* name : {"seed_small.mcap", "seed_chunks.mcap", "seed_empty.mcap", "seed_transparent.mcap"})
      read_file((folder / name).string());  // throws if a seed is not the valid file it should be
    const Salvage cut = salvage_bytes(read_whole_file((folder / "seed_unfinished.mcap").string()));
    if (cut.why_stopped.empty() || cut.recording.messages.size() != 4)
      throw std::runtime_error("the unfinished seed does not salvage to its 4 messages of 2 chunks");
  } catch (const std::exception& e) {
    std::cerr << "make_mcap_seeds: " << e.what() << "\n";
    return 1;
  }
  std::cout << "make_mcap_seeds: 5 seeds in " << folder.string() << "\n";
  return 0;
}
