// Independent check of a recording with the MCAP and OMG IDL libraries that Foxglove uses:
// reads FILE twice, linearly (McapStreamReader, every record, CRCs checked) and through the
// summary and indexes (McapIndexedReader), decodes every message with
// @foxglove/omgidl-serialization against the IDL embedded in its schema, and prints JSON:
// per-topic counts, first and last decoded values, a digest of the bytes, and with --series
// the VehicleState steps, times and positions. Exits 1 with a message on any failure.
//   node check_mcap.js FILE [--series]
"use strict";
const fs = require("fs");
const crypto = require("crypto");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader } = require("@foxglove/omgidl-serialization");
const fzstd = require("fzstd");

const decompressHandlers = { zstd: (buffer) => fzstd.decompress(buffer) };

function plain(value) {  // BigInt and typed arrays to JSON-friendly values
  if (typeof value === "bigint") return Number(value);
  if (ArrayBuffer.isView(value)) return Array.from(value, plain);
  if (Array.isArray(value)) return value.map(plain);
  if (value && typeof value === "object") {
    const out = {};
    for (const [k, v] of Object.entries(value)) out[k] = plain(v);
    return out;
  }
  return value;
}

function readLinearly(bytes) {
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  reader.append(bytes);
  const schemas = new Map(), channels = new Map(), messages = [];
  let footer = false;
  for (let record; (record = reader.nextRecord()) !== undefined; ) {
    if (record.type === "Schema") schemas.set(record.id, record);
    else if (record.type === "Channel") channels.set(record.id, record);
    else if (record.type === "Message") messages.push(record);
    else if (record.type === "Footer") footer = true;
  }
  if (!reader.done()) throw new Error("the stream reader did not reach the end of the file");
  if (!footer) throw new Error("no Footer record");
  return { schemas, channels, messages };
}

async function readIndexed(bytes) {
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const messages = [];
  for await (const m of reader.readMessages({ validateCrcs: true })) messages.push(m);
  return { reader, messages };
}

async function main() {
  const [file, ...flags] = process.argv.slice(2);
  if (!file) throw new Error("usage: node check_mcap.js FILE [--series]");
  const bytes = new Uint8Array(fs.readFileSync(file));
  const linear = readLinearly(bytes);
  const indexed = await readIndexed(bytes);
  const stats = indexed.reader.statistics;
  if (!stats) throw new Error("no Statistics record");
  if (Number(stats.messageCount) !== linear.messages.length || indexed.messages.length !== linear.messages.length)
    throw new Error(`message counts differ: statistics ${stats.messageCount}, linear ${linear.messages.length}, ` +
                    `indexed ${indexed.messages.length}`);

  const decoders = new Map();
  for (const [id, channel] of linear.channels) {
    const schema = linear.schemas.get(channel.schemaId);
    if (!schema || schema.encoding !== "omgidl" || channel.messageEncoding !== "cdr")
      throw new Error(`channel ${channel.topic}: expected an omgidl schema and cdr messages`);
    const definitions = parseIDL(new TextDecoder().decode(schema.data));
    decoders.set(id, { channel, schema, reader: new MessageReader(schema.name, definitions) });
  }

  const topics = {};
  const series = [];
  for (const [, d] of decoders) {
    topics[d.channel.topic] = { count: 0, schema: d.schema.name, qos_profile: d.channel.metadata.get("qos_profile"),
                                statistics_count: Number(stats.channelMessageCounts.get(d.channel.id) ?? 0n),
                                digest: crypto.createHash("sha256"), sequences_in_order: true };
  }
  for (const m of linear.messages) {
    const d = decoders.get(m.channelId);
    const t = topics[d.channel.topic];
    const value = plain(d.reader.readMessage(m.data));
    if (m.sequence !== t.count) t.sequences_in_order = false;
    if (t.count === 0) t.first = value;
    t.last = value;
    t.count += 1;
    t.digest.update(m.data);
    if (d.channel.topic === "VehicleState" && flags.includes("--series"))
      series.push([value.step, value.time, ...value.position]);
  }
  for (const t of Object.values(topics)) t.digest = t.digest.digest("hex");
  const out = { file, messages: linear.messages.length, chunks: indexed.reader.chunkIndexes.length,
                library: indexed.reader.header.library, topics };
  if (flags.includes("--series")) out.vehicle_state_series = series;
  process.stdout.write(JSON.stringify(out) + "\n");
}

main().catch((e) => {
  process.stderr.write(`check_mcap: ${e && e.message ? e.message : e}\n`);
  process.exit(1);
});
