#include "mcap/reader.hpp"

#include "encoding.hpp"
#include "mcap/writer.hpp"

#define ZSTD_STATIC_LINKING_ONLY  // ZSTD_decompressBound
#include <zstd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>

namespace flight::mcap {
namespace {

using detail::Cursor;

constexpr std::uint64_t record_prefix = 1 + 8;              // opcode and content length
constexpr std::uint64_t footer_record = record_prefix + 20;  // summary_start, offset_start, crc
constexpr std::uint64_t largest_chunk = std::uint64_t{1} << 30;  // [bytes] refused beyond

std::string opcode_name(std::uint8_t op) {
  static const char* names[] = {"?", "Header", "Footer", "Schema", "Channel", "Message", "Chunk",
                                "MessageIndex", "ChunkIndex", "Attachment", "AttachmentIndex",
                                "Statistics", "Metadata", "MetadataIndex", "SummaryOffset", "DataEnd"};
  return op < std::size(names) ? names[op] : "record 0x" + std::to_string(op);
}

struct RawRecord {
  std::uint8_t opcode;
  std::uint64_t offset;  // [bytes] of its opcode in the file (or in the chunk's records)
  std::span<const std::uint8_t> content;
};

// Reads one record's opcode and length and checks its content is all there.
RawRecord next_record(Cursor& in, std::uint64_t base, const char* where) {
  const std::uint64_t offset = base + in.position();
  const std::uint8_t opcode = in.u8();
  const std::uint64_t length = in.u64();
  if (length > in.remaining())
    in.fail(std::string(where) + ": " + opcode_name(opcode) + " record at byte " + std::to_string(offset) +
            " is truncated: its length says " + std::to_string(length) + " bytes, " +
            std::to_string(in.remaining()) + " are left");
  return {opcode, offset, in.bytes(length)};
}

Cursor content_cursor(const RawRecord& r) {
  return Cursor(r.content, opcode_name(r.opcode) + " record at byte " + std::to_string(r.offset),
                r.offset + record_prefix);
}

Schema parse_schema(const RawRecord& r) {
  Cursor c = content_cursor(r);
  Schema s;
  s.id = c.u16();
  s.name = c.string();
  s.encoding = c.string();
  const auto data = c.bytes(c.u32());
  s.data.assign(data.begin(), data.end());
  if (s.id == 0) c.fail("schema id 0 is reserved");
  return s;
}

Channel parse_channel(const RawRecord& r) {
  Cursor c = content_cursor(r);
  Channel ch;
  ch.id = c.u16();
  ch.schema_id = c.u16();
  ch.topic = c.string();
  ch.message_encoding = c.string();
  Cursor map(c.bytes(c.u32()), "metadata of channel " + ch.topic, r.offset);
  while (map.remaining() > 0) {
    std::string key = map.string();
    ch.metadata[key] = map.string();
  }
  return ch;
}

Message parse_message(const RawRecord& r) {
  Cursor c = content_cursor(r);
  Message m;
  m.channel_id = c.u16();
  m.sequence = c.u32();
  m.log_time = c.u64();
  m.publish_time = c.u64();
  const auto data = c.rest();
  m.data.assign(data.begin(), data.end());
  return m;
}

MessageIndex parse_message_index(const RawRecord& r) {
  Cursor c = content_cursor(r);
  MessageIndex index;
  index.file_offset = r.offset;
  index.channel_id = c.u16();
  Cursor array(c.bytes(c.u32()), "entries of the MessageIndex at byte " + std::to_string(r.offset), r.offset);
  while (array.remaining() > 0) {
    MessageIndexEntry e;
    e.log_time = array.u64();
    e.offset = array.u64();
    index.entries.push_back(e);
  }
  return index;
}

ChunkIndex parse_chunk_index(const RawRecord& r) {
  Cursor c = content_cursor(r);
  ChunkIndex i;
  i.message_start_time = c.u64();
  i.message_end_time = c.u64();
  i.chunk_start_offset = c.u64();
  i.chunk_length = c.u64();
  Cursor map(c.bytes(c.u32()), "message index offsets of the ChunkIndex at byte " + std::to_string(r.offset), r.offset);
  while (map.remaining() > 0) {
    const std::uint16_t channel = map.u16();
    i.message_index_offsets[channel] = map.u64();
  }
  i.message_index_length = c.u64();
  i.compression = c.string();
  i.compressed_size = c.u64();
  i.uncompressed_size = c.u64();
  return i;
}

Statistics parse_statistics(const RawRecord& r) {
  Cursor c = content_cursor(r);
  Statistics s;
  s.message_count = c.u64();
  s.schema_count = c.u16();
  s.channel_count = c.u32();
  s.attachment_count = c.u32();
  s.metadata_count = c.u32();
  s.chunk_count = c.u32();
  s.message_start_time = c.u64();
  s.message_end_time = c.u64();
  Cursor map(c.bytes(c.u32()), "channel message counts of the Statistics", r.offset);
  while (map.remaining() > 0) {
    const std::uint16_t channel = map.u16();
    s.channel_message_counts[channel] = map.u64();
  }
  return s;
}

// Decompresses in steps, so that the records grow only as zstd really produces them: a frame
// header may claim any content size (ZSTD_decompressBound trusts it), and a 96-byte file whose
// chunk and frame both claim 1 GiB made the reader allocate and zero 1 GiB, twice, before zstd
// found the frame empty (found reviewing the reader for fuzz/mcap_fuzz.cpp: 25 s and 1.2 GB RSS on that
// one input). Memory now follows the real output.
std::vector<std::uint8_t> decompress_zstd(Cursor& c, std::span<const std::uint8_t> compressed, std::uint64_t size) {
  std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> context(ZSTD_createDCtx(), ZSTD_freeDCtx);
  if (!context) c.fail("zstd: cannot create a decompression context");
  std::vector<std::uint8_t> out, step(ZSTD_DStreamOutSize());
  // Room for a plausible ratio up front (recordings compress about 10:1), never for a claim.
  constexpr std::uint64_t plausible_ratio = 64;
  out.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(size, plausible_ratio * compressed.size())));
  ZSTD_inBuffer input{compressed.data(), compressed.size(), 0};
  std::size_t frame_open = 1;  // 0 once the last frame is decoded and flushed
  while (input.pos < input.size || frame_open != 0) {
    ZSTD_outBuffer output{step.data(), step.size(), 0};
    const std::size_t consumed_before = input.pos;
    frame_open = ZSTD_decompressStream(context.get(), &output, &input);
    if (ZSTD_isError(frame_open)) c.fail(std::string("zstd: ") + ZSTD_getErrorName(frame_open));
    if (out.size() + output.pos > size) c.fail("decompresses to more than the " + std::to_string(size) + " bytes the chunk says");
    out.insert(out.end(), step.begin(), step.begin() + static_cast<std::ptrdiff_t>(output.pos));
    if (output.pos == 0 && input.pos == consumed_before) c.fail("the zstd frame is truncated");
  }
  if (out.size() != size)
    c.fail("decompressed to " + std::to_string(out.size()) + " bytes, the chunk says " + std::to_string(size));
  return out;
}

std::vector<std::uint8_t> decompress(Cursor& c, const std::string& compression,
                                     std::span<const std::uint8_t> compressed, std::uint64_t size) {
  if (size > largest_chunk) c.fail("uncompressed size " + std::to_string(size) + " bytes is beyond reason");
  if (compression.empty()) {
    if (compressed.size() != size) c.fail("an uncompressed chunk whose sizes disagree");
    return {compressed.begin(), compressed.end()};
  }
  if (compression != "zstd") c.fail("compression \"" + compression + "\" is not supported (zstd or none)");
  const unsigned long long framed = ZSTD_getFrameContentSize(compressed.data(), compressed.size());
  if (framed == ZSTD_CONTENTSIZE_ERROR) c.fail("the zstd frame is damaged");
  if (framed != ZSTD_CONTENTSIZE_UNKNOWN && framed != size)
    c.fail("the zstd frame holds " + std::to_string(framed) + " bytes, the chunk says " + std::to_string(size));
  // Never allocate more than the compressed bytes can possibly expand to.
  const unsigned long long bound = ZSTD_decompressBound(compressed.data(), compressed.size());
  if (bound == ZSTD_CONTENTSIZE_ERROR || size > bound)
    c.fail("the chunk says " + std::to_string(size) + " bytes, more than its zstd frames can hold");
  return decompress_zstd(c, compressed, size);
}

// The reading state: what has been found so far, kept when a later record is damaged.
class Scanner {
 public:
  explicit Scanner(Recording& out) : out_(out) {}

  void add_schema(const Schema& s) {
    auto same = std::find_if(out_.schemas.begin(), out_.schemas.end(), [&](const Schema& x) { return x.id == s.id; });
    if (same == out_.schemas.end()) out_.schemas.push_back(s);
  }
  void add_channel(const Channel& ch, Cursor& where) {
    if (!out_.schema(ch.schema_id) && ch.schema_id != 0)
      where.fail("channel " + ch.topic + " refers to schema " + std::to_string(ch.schema_id) + ", not defined before it");
    if (!out_.channel(ch.id)) out_.channels.push_back(ch);
  }
  void add_message(Message m, std::vector<Message>& into, Cursor& where) {
    if (!out_.channel(m.channel_id))
      where.fail("a message on channel " + std::to_string(m.channel_id) + ", not defined before it");
    into.push_back(std::move(m));
  }

  ChunkRecord parse_chunk(const RawRecord& r, std::vector<Message>& messages) {
    Cursor c = content_cursor(r);
    ChunkRecord chunk;
    chunk.index.chunk_start_offset = r.offset;
    chunk.index.chunk_length = record_prefix + r.content.size();
    chunk.index.message_start_time = c.u64();
    chunk.index.message_end_time = c.u64();
    chunk.index.uncompressed_size = c.u64();
    chunk.uncompressed_crc = c.u32();
    chunk.index.compression = c.string();
    const auto compressed = c.bytes(c.u64());
    chunk.index.compressed_size = compressed.size();
    chunk.records = decompress(c, chunk.index.compression, compressed, chunk.index.uncompressed_size);
    if (chunk.uncompressed_crc != 0) {
      const std::uint32_t crc = crc32(chunk.records.data(), chunk.records.size());
      if (crc != chunk.uncompressed_crc)
        c.fail("CRC mismatch of the uncompressed records: computed " + std::to_string(crc) + ", stored " +
               std::to_string(chunk.uncompressed_crc));
    }
    Cursor inner(chunk.records, "the records of the Chunk at byte " + std::to_string(r.offset), 0);
    while (inner.remaining() > 0) {
      const RawRecord record = next_record(inner, 0, "inside a chunk");
      Cursor at(record.content, opcode_name(record.opcode) + " record at offset " + std::to_string(record.offset) +
                                    " in the Chunk at byte " + std::to_string(r.offset), 0);
      switch (static_cast<Opcode>(record.opcode)) {
        case Opcode::schema: add_schema(parse_schema(record)); break;
        case Opcode::channel: add_channel(parse_channel(record), at); break;
        case Opcode::message: add_message(parse_message(record), messages, at); break;
        default: at.fail("not allowed inside a chunk");
      }
    }
    return chunk;
  }

  // Reads the data section in order; returns the offset just past DataEnd. Throws at the
  // first damage, with everything before it kept in out_.
  std::uint64_t scan(std::span<const std::uint8_t> file) {
    Cursor in(file, "the file", 0);
    const auto head = in.bytes(std::min<std::size_t>(magic.size(), in.remaining()));
    if (head.size() < magic.size() || !std::equal(magic.begin(), magic.end(), head.begin()))
      in.fail("not an MCAP file (no leading magic bytes)");
    const RawRecord header = next_record(in, 0, "the header");
    if (header.opcode != static_cast<std::uint8_t>(Opcode::header)) in.fail("the first record is not a Header");
    Cursor h = content_cursor(header);
    out_.header_profile = h.string();
    out_.header_library = h.string();

    while (true) {
      if (in.remaining() == 0) in.fail("the file ends before its DataEnd record (unfinished: was the recorder killed?)");
      const RawRecord r = next_record(in, 0, "the data section");
      Cursor at = content_cursor(r);
      switch (static_cast<Opcode>(r.opcode)) {
        case Opcode::schema: add_schema(parse_schema(r)); break;
        case Opcode::channel: add_channel(parse_channel(r), at); break;
        case Opcode::message: add_message(parse_message(r), out_.messages, at); break;
        case Opcode::chunk: {
          std::vector<Message> messages;
          ChunkRecord chunk = parse_chunk(r, messages);
          out_.messages.insert(out_.messages.end(), std::make_move_iterator(messages.begin()),
                               std::make_move_iterator(messages.end()));
          out_.chunks.push_back(std::move(chunk));
          break;
        }
        case Opcode::message_index:
          if (out_.chunks.empty()) at.fail("a MessageIndex before any chunk");
          out_.chunks.back().message_indexes.push_back(parse_message_index(r));
          break;
        case Opcode::data_end: {
          const std::uint32_t stored = at.u32();
          if (stored != 0) {
            const std::uint32_t crc = crc32(file.data(), r.offset);
            if (crc != stored)
              at.fail("data section CRC mismatch: computed " + std::to_string(crc) + ", stored " + std::to_string(stored));
          }
          return r.offset + record_prefix + r.content.size();
        }
        case Opcode::header:
        case Opcode::footer:
          at.fail("a " + opcode_name(r.opcode) + " inside the data section");
        default: break;  // attachments, metadata, future records: skipped as the spec asks
      }
    }
  }

 private:
  Recording& out_;
};

void read_summary(std::span<const std::uint8_t> file, std::uint64_t data_end, Recording& out) {
  Cursor whole(file, "the file", 0);
  if (file.size() < data_end + footer_record + magic.size())
    whole.fail("the file ends after its DataEnd without a Footer");
  const std::uint64_t footer_at = file.size() - magic.size() - footer_record;
  if (!std::equal(magic.begin(), magic.end(), file.end() - magic.size())) whole.fail("no closing magic bytes");
  Cursor footer(file.subspan(footer_at), "the Footer at byte " + std::to_string(footer_at), footer_at);
  if (footer.u8() != static_cast<std::uint8_t>(Opcode::footer) || footer.u64() != 20) footer.fail("not a Footer record");
  const std::uint64_t summary_start = footer.u64();
  const std::uint64_t offsets_start = footer.u64();
  const std::uint32_t summary_crc = footer.u32();
  if (summary_start == 0) footer.fail("the file has no summary section");
  if (summary_start != data_end) footer.fail("summary_start " + std::to_string(summary_start) +
                                             " is not where the data section ends (" + std::to_string(data_end) + ")");
  const std::uint64_t summary_end = offsets_start != 0 ? offsets_start : footer_at;
  if (summary_end < summary_start || summary_end > footer_at) footer.fail("summary_offset_start is out of range");
  if (summary_crc != 0) {
    const std::uint32_t crc = crc32(file.data() + summary_start, footer_at + record_prefix + 16 - summary_start);
    if (crc != summary_crc)
      footer.fail("summary CRC mismatch: computed " + std::to_string(crc) + ", stored " + std::to_string(summary_crc));
  }
  bool has_statistics = false;
  Cursor summary(file.subspan(summary_start, summary_end - summary_start), "the summary section", summary_start);
  while (summary.remaining() > 0) {
    const RawRecord r = next_record(summary, summary_start, "the summary section");
    switch (static_cast<Opcode>(r.opcode)) {
      case Opcode::schema: out.summary_schemas.push_back(parse_schema(r)); break;
      case Opcode::channel: out.summary_channels.push_back(parse_channel(r)); break;
      case Opcode::chunk_index: out.chunk_indexes.push_back(parse_chunk_index(r)); break;
      case Opcode::statistics: out.statistics = parse_statistics(r); has_statistics = true; break;
      default: break;
    }
  }
  if (!has_statistics) summary.fail("no Statistics record");
  Cursor offsets(file.subspan(summary_end, footer_at - summary_end), "the summary offset section", summary_end);
  while (offsets.remaining() > 0) {
    const RawRecord r = next_record(offsets, summary_end, "the summary offset section");
    if (r.opcode != static_cast<std::uint8_t>(Opcode::summary_offset)) continue;
    Cursor c = content_cursor(r);
    SummaryOffset s;
    s.group_opcode = static_cast<Opcode>(c.u8());
    s.group_start = c.u64();
    s.group_length = c.u64();
    if (s.group_start < summary_start || s.group_start + s.group_length > summary_end)
      c.fail("the group it points at is outside the summary section");
    out.summary_offsets.push_back(s);
  }
}

bool same_chunk(const ChunkIndex& a, const ChunkIndex& b) {
  return a.message_start_time == b.message_start_time && a.message_end_time == b.message_end_time &&
         a.chunk_start_offset == b.chunk_start_offset && a.chunk_length == b.chunk_length &&
         a.compression == b.compression && a.compressed_size == b.compressed_size &&
         a.uncompressed_size == b.uncompressed_size;
}

// The summary must describe the data section exactly: otherwise an indexed reader (Foxglove)
// would show something else than a linear one.
void check_summary(const Recording& r) {
  auto fail = [](const std::string& why) { throw FormatError("the summary does not match the data: " + why); };
  if (r.chunk_indexes.size() != r.chunks.size())
    fail(std::to_string(r.chunk_indexes.size()) + " chunk indexes for " + std::to_string(r.chunks.size()) + " chunks");
  for (std::size_t i = 0; i < r.chunks.size(); ++i) {
    const ChunkIndex& index = r.chunk_indexes[i];
    const ChunkRecord& chunk = r.chunks[i];
    if (!same_chunk(index, chunk.index)) fail("chunk index " + std::to_string(i) + " does not describe its chunk");
    if (index.message_index_offsets.size() != chunk.message_indexes.size())
      fail("chunk " + std::to_string(i) + " has a different number of message indexes");
    for (const MessageIndex& m : chunk.message_indexes) {
      auto at = index.message_index_offsets.find(m.channel_id);
      if (at == index.message_index_offsets.end() || at->second != m.file_offset)
        fail("the message index offset of channel " + std::to_string(m.channel_id) + " in chunk " + std::to_string(i));
    }
  }
  const Statistics& s = r.statistics;
  if (s.message_count != r.messages.size())
    fail("statistics count " + std::to_string(s.message_count) + " messages, the data holds " + std::to_string(r.messages.size()));
  if (s.chunk_count != r.chunks.size() || s.channel_count != r.channels.size() || s.schema_count != r.schemas.size())
    fail("statistics count other numbers of chunks, channels or schemas");
  std::map<std::uint16_t, std::uint64_t> counts;
  for (const auto& c : r.channels) counts[c.id] = 0;
  for (const auto& m : r.messages) ++counts[m.channel_id];
  for (const auto& [channel, count] : s.channel_message_counts)
    if (counts[channel] != count) fail("the message count of channel " + std::to_string(channel));
  if (r.summary_schemas != r.schemas || r.summary_channels != r.channels) fail("its schemas or channels");
}

// Every message index entry must point at a Message record of its channel and log time.
void check_message_indexes(const ChunkRecord& chunk) {
  for (const MessageIndex& index : chunk.message_indexes) {
    for (const MessageIndexEntry& e : index.entries) {
      Cursor c(chunk.records, "the MessageIndex at byte " + std::to_string(index.file_offset), 0);
      if (e.offset >= chunk.records.size()) c.fail("an entry points past its chunk");
      c.bytes(e.offset);
      const RawRecord r = next_record(c, 0, "a message index target");
      if (r.opcode != static_cast<std::uint8_t>(Opcode::message)) c.fail("an entry does not point at a Message");
      const Message m = parse_message(r);
      if (m.channel_id != index.channel_id || m.log_time != e.log_time)
        c.fail("an entry points at a message of another channel or time");
    }
  }
}

}  // namespace

const Channel* Recording::channel(std::uint16_t id) const {
  auto it = std::find_if(channels.begin(), channels.end(), [&](const Channel& c) { return c.id == id; });
  return it == channels.end() ? nullptr : &*it;
}

const Schema* Recording::schema(std::uint16_t id) const {
  auto it = std::find_if(schemas.begin(), schemas.end(), [&](const Schema& s) { return s.id == id; });
  return it == schemas.end() ? nullptr : &*it;
}

std::vector<std::uint8_t> read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

Recording read_bytes(const std::vector<std::uint8_t>& bytes) {
  Recording r;
  Scanner scanner(r);
  const std::uint64_t data_end = scanner.scan(bytes);
  read_summary(bytes, data_end, r);
  for (const ChunkRecord& chunk : r.chunks) check_message_indexes(chunk);
  check_summary(r);
  r.finished = true;
  return r;
}

Recording read_file(const std::string& path) {
  try {
    return read_bytes(read_whole_file(path));
  } catch (const FormatError& e) {
    throw FormatError(path + ": " + e.what());
  }
}

Salvage salvage_bytes(const std::vector<std::uint8_t>& bytes) {
  Salvage s;
  try {
    s.recording = read_bytes(bytes);
  } catch (const FormatError& whole_file) {
    // Read again linearly, keeping everything up to the first damage.
    s.recording = Recording{};
    s.why_stopped = whole_file.what();
    try {
      Scanner(s.recording).scan(bytes);
    } catch (const FormatError& first_damage) {
      s.why_stopped = first_damage.what();
    }
  }
  return s;
}

Salvage recover(const std::string& in_path, const std::string& out_path) {
  Salvage s = salvage_bytes(read_whole_file(in_path));
  const Recording& r = s.recording;
  if (r.channels.empty() && r.messages.empty() && !s.why_stopped.empty())
    throw FormatError(in_path + ": nothing to recover: " + s.why_stopped);
  WriterOptions options;
  options.profile = r.header_profile;
  options.library = r.header_library.empty() ? "flight-recorder (recovered)" : r.header_library + " (recovered)";
  Writer out(out_path, options);
  for (const Schema& schema : r.schemas) out.add_schema(schema);
  for (const Channel& channel : r.channels) out.add_channel(channel);
  for (const Message& m : r.messages) out.write(m);
  out.close();
  return s;
}

}  // namespace flight::mcap
