// The MCAP writer and reader: a round trip of random messages, the chunk boundaries and every
// index pointing where it says (decoded here by hand from the spec's layout, not with the
// reader), truncation refused with a clear message and recovered, and random damage never
// crashing the reader. The independent check with Foxglove's readers is check_mcap.js.
#include "mcap/reader.hpp"
#include "mcap/writer.hpp"

#include <gtest/gtest.h>
#include <zlib.h>
#include <zstd.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace flight::mcap {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("mcap_test_" + std::to_string(::getpid()) + "_" + name)).string();
}

void write_whole_file(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// Little-endian fields read by hand, independently of the library's cursor.
std::uint64_t le(const std::vector<std::uint8_t>& b, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | b.at(at + static_cast<std::size_t>(i));
  return v;
}

struct Fixture {
  std::vector<Schema> schemas{{1, "test::A", "omgidl", "module test { struct A { long x; }; };"},
                              {2, "test::B", "omgidl", "module test { struct B { double y; }; };"}};
  std::vector<Channel> channels{{1, 1, "A", "cdr", {{"qos_profile", "step_stream"}}},
                                {2, 2, "B", "cdr", {{"qos_profile", "latched"}}},
                                {7, 1, "A2", "cdr", {}}};
  std::vector<Message> messages;

  explicit Fixture(std::size_t count, unsigned seed = 7) {
    std::mt19937 random(seed);
    std::map<std::uint16_t, std::uint32_t> sequence;
    std::uint64_t time = 1'700'000'000'000'000'000ull;
    for (std::size_t i = 0; i < count; ++i) {
      Message m;
      m.channel_id = channels[random() % channels.size()].id;
      m.sequence = sequence[m.channel_id]++;
      time += random() % 1000;
      m.log_time = time;
      m.publish_time = time - random() % 100;
      m.data.resize(random() % 300);
      for (auto& byte : m.data) byte = static_cast<std::uint8_t>(random() % 7);  // compressible
      messages.push_back(std::move(m));
    }
  }

  void write(const std::string& path, WriterOptions options, bool close = true) const {
    Writer writer(path, options);
    for (const auto& s : schemas) writer.add_schema(s);
    for (const auto& c : channels) writer.add_channel(c);
    for (const auto& m : messages) writer.write(m);
    if (close) writer.close();
  }
};

TEST(McapRoundTrip, EveryMessageComesBackWithItsBytesTimesAndSequence) {
  const Fixture f(3000);
  const std::string path = temp_path("round_trip.mcap");
  WriterOptions options;
  options.chunk_bytes = 16 * 1024;
  f.write(path, options);
  const Recording r = read_file(path);
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.header_profile, "");
  EXPECT_EQ(r.schemas, f.schemas);
  EXPECT_EQ(r.channels, f.channels);
  ASSERT_EQ(r.messages.size(), f.messages.size());
  for (std::size_t i = 0; i < f.messages.size(); ++i) ASSERT_EQ(r.messages[i], f.messages[i]) << "message " << i;
  EXPECT_EQ(r.statistics.message_count, f.messages.size());
  EXPECT_GT(r.chunks.size(), 5u);
  std::filesystem::remove(path);
}

TEST(McapChunks, ChunksCloseAtTheConfiguredMessageCount) {
  const Fixture f(1000);
  const std::string path = temp_path("chunk_count.mcap");
  WriterOptions options;
  options.chunk_messages = 64;
  f.write(path, options);
  const Recording r = read_file(path);
  ASSERT_EQ(r.chunks.size(), (1000 + 63) / 64);
  for (std::size_t i = 0; i < r.chunks.size(); ++i) {
    std::size_t in_chunk = 0;
    for (const auto& index : r.chunks[i].message_indexes) in_chunk += index.entries.size();
    EXPECT_EQ(in_chunk, i + 1 < r.chunks.size() ? 64u : 1000u % 64u) << "chunk " << i;
  }
  std::filesystem::remove(path);
}

// Follows the footer, the chunk indexes and the message indexes by hand with zlib and zstd.
TEST(McapIndexes, FooterChunkAndMessageIndexesPointAtTheirRecords) {
  const Fixture f(2000, 11);
  const std::string path = temp_path("indexes.mcap");
  WriterOptions options;
  options.chunk_bytes = 8 * 1024;
  f.write(path, options);
  const std::vector<std::uint8_t> b = read_whole_file(path);
  const Recording r = read_file(path);

  const std::size_t footer = b.size() - 8 - 29;
  ASSERT_EQ(b[footer], 0x02);
  const std::uint64_t summary_start = le(b, footer + 9, 8);
  const std::uint32_t summary_crc = static_cast<std::uint32_t>(le(b, footer + 25, 4));
  EXPECT_EQ(summary_crc, ::crc32(0, b.data() + summary_start, static_cast<uInt>(footer + 25 - summary_start)));
  // The record just before the summary is DataEnd with the CRC of everything before it.
  const std::size_t data_end = summary_start - 13;
  ASSERT_EQ(b[data_end], 0x0F);
  EXPECT_EQ(le(b, data_end + 9, 4), ::crc32(0, b.data(), static_cast<uInt>(data_end)));

  std::size_t messages_found = 0;
  ASSERT_EQ(r.chunk_indexes.size(), r.chunks.size());
  for (const ChunkIndex& index : r.chunk_indexes) {
    const std::size_t at = index.chunk_start_offset;
    ASSERT_EQ(b[at], 0x06) << "chunk index points at a chunk";
    EXPECT_EQ(le(b, at + 1, 8) + 9, index.chunk_length);
    const std::uint64_t uncompressed_size = le(b, at + 9 + 16, 8);
    const std::uint32_t crc = static_cast<std::uint32_t>(le(b, at + 9 + 24, 4));
    const std::uint64_t compression_length = le(b, at + 9 + 28, 4);
    const std::size_t records_at = at + 9 + 32 + compression_length + 8;
    std::vector<std::uint8_t> records(uncompressed_size);
    ASSERT_EQ(ZSTD_decompress(records.data(), records.size(), b.data() + records_at, index.compressed_size),
              uncompressed_size);
    EXPECT_EQ(crc, ::crc32(0, records.data(), static_cast<uInt>(records.size())));
    for (const auto& [channel, offset] : index.message_index_offsets) {
      ASSERT_EQ(b[offset], 0x07) << "points at a MessageIndex";
      EXPECT_EQ(le(b, offset + 9, 2), channel);
      const std::uint64_t array_length = le(b, offset + 11, 4);
      for (std::size_t e = 0; e < array_length; e += 16) {
        const std::uint64_t log_time = le(b, offset + 15 + e, 8);
        const std::uint64_t message_at = le(b, offset + 15 + e + 8, 8);
        ASSERT_EQ(records.at(message_at), 0x05) << "entry points at a Message";
        EXPECT_EQ(le(records, message_at + 9, 2), channel);
        EXPECT_EQ(le(records, message_at + 9 + 6, 8), log_time);
        ++messages_found;
      }
    }
  }
  EXPECT_EQ(messages_found, f.messages.size());
  std::filesystem::remove(path);
}

TEST(McapTruncation, AFileCutShortIsRefusedNamingTheProblem) {
  const Fixture f(500);
  const std::string path = temp_path("cut.mcap");
  WriterOptions options;
  options.chunk_messages = 50;
  f.write(path, options);
  std::vector<std::uint8_t> b = read_whole_file(path);
  b.resize(b.size() * 2 / 3);
  try {
    read_bytes(b);
    FAIL() << "a truncated file was accepted";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// A writer killed mid-flight leaves its finished chunks on disk and nothing after them.
TEST(McapRecover, RecoverKeepsEveryMessageOfTheCompleteChunks) {
  const Fixture f(1000, 3);
  const std::string killed = temp_path("killed.mcap"), recovered = temp_path("recovered.mcap");
  WriterOptions options;
  options.chunk_messages = 100;
  {
    Fixture partial = f;
    partial.messages.resize(750);  // 7 complete chunks, 50 messages in the open one
    Writer writer(killed, options);
    for (const auto& s : partial.schemas) writer.add_schema(s);
    for (const auto& c : partial.channels) writer.add_channel(c);
    for (const auto& m : partial.messages) writer.write(m);
    // Simulate SIGKILL: copy the bytes on disk now, before the destructor finishes the file.
    const auto on_disk = read_whole_file(killed);
    write_whole_file(killed + ".snapshot", on_disk);
  }
  std::filesystem::rename(killed + ".snapshot", killed);
  EXPECT_THROW(read_file(killed), FormatError);
  const Salvage s = recover(killed, recovered);
  EXPECT_NE(s.why_stopped.find("DataEnd"), std::string::npos) << s.why_stopped;
  const Recording r = read_file(recovered);
  ASSERT_EQ(r.messages.size(), 700u);
  for (std::size_t i = 0; i < 700; ++i) ASSERT_EQ(r.messages[i], f.messages[i]);
  EXPECT_EQ(r.channels, f.channels);
  std::filesystem::remove(killed);
  std::filesystem::remove(recovered);
}

TEST(McapRecover, ACutInsideAChunkLosesOnlyThatChunk) {
  const Fixture f(400, 5);
  const std::string path = temp_path("cut_chunk.mcap"), recovered = temp_path("cut_chunk_recovered.mcap");
  WriterOptions options;
  options.chunk_messages = 100;
  f.write(path, options);
  const Recording whole = read_file(path);
  std::vector<std::uint8_t> b = read_whole_file(path);
  b.resize(whole.chunks[2].index.chunk_start_offset + whole.chunks[2].index.chunk_length / 2);
  write_whole_file(path, b);
  recover(path, recovered);
  EXPECT_EQ(read_file(recovered).messages.size(), 200u);
  std::filesystem::remove(path);
  std::filesystem::remove(recovered);
}

TEST(McapRobustness, RandomByteFlipsAreRefusedOrReadButNeverCrash) {
  const Fixture f(300, 9);
  const std::string path = temp_path("flips.mcap");
  WriterOptions options;
  options.chunk_messages = 40;
  f.write(path, options);
  const std::vector<std::uint8_t> good = read_whole_file(path);
  std::filesystem::remove(path);
  std::mt19937 random(2024);
  int refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<std::uint8_t> bad = good;
    const int flips = 1 + static_cast<int>(random() % 4);
    for (int k = 0; k < flips; ++k) bad[random() % bad.size()] ^= static_cast<std::uint8_t>(1u << (random() % 8));
    if (trial % 10 == 0) bad.resize(random() % bad.size());
    try {
      read_bytes(bad);
    } catch (const FormatError&) {
      ++refused;
    }
    (void)salvage_bytes(bad);
  }
  // Every byte is covered by a CRC or checked structure, except message payload bytes inside
  // chunks are CRC'd too: so nearly every damaged file must be refused.
  EXPECT_GT(refused, 2900);
}

TEST(McapRobustness, AChunkClaimingAHugeSizeIsRefusedWithoutAllocatingIt) {
  const Fixture f(200, 13);
  const std::string path = temp_path("huge.mcap");
  WriterOptions options;
  options.chunk_messages = 50;
  f.write(path, options);
  const Recording r = read_file(path);
  std::vector<std::uint8_t> b = read_whole_file(path);
  std::filesystem::remove(path);
  // uncompressed_size sits 16 bytes into the chunk's content; the reader must see the lie
  // before it allocates.
  for (std::uint64_t claimed : {std::uint64_t{1} << 29, std::uint64_t{1} << 40, ~std::uint64_t{0}}) {
    std::vector<std::uint8_t> bad = b;
    const std::size_t field = r.chunks[1].index.chunk_start_offset + 9 + 16;
    for (int i = 0; i < 8; ++i) bad[field + i] = static_cast<std::uint8_t>(claimed >> (8 * i));
    try {
      read_bytes(bad);
      FAIL() << "a chunk claiming " << claimed << " bytes was accepted";
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find("Chunk record"), std::string::npos) << e.what();
    }
    EXPECT_EQ(salvage_bytes(bad).recording.messages.size(), 50u) << "the chunk before it survives";
  }
}

}  // namespace
}  // namespace flight::mcap
