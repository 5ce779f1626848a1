// Conformance: recordings written by cohort's MCAP writer, read by an independent implementation
// (npm @mcap/core), with every CRC checked. Compares counts and contents with expected.json,
// which the C++ writer produced alongside the files.
//
// Usage: node conformance.mjs DIR   (DIR holds the .mcap files and expected.json)
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { crc32 } from "@foxglove/crc";
import { execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import path from "node:path";

const dir = process.argv[2];
if (!dir) {
  console.error("usage: node conformance.mjs DIR");
  process.exit(2);
}

let failures = 0;
let checks = 0;
function check(cond, what) {
  ++checks;
  if (!cond) {
    ++failures;
    console.error(`FAIL: ${what}`);
  }
}

// Node 20's zlib has no zstd: decompress with the command-line tools, and insist on the size the
// chunk declares.
function decompressWith(tool) {
  return (buffer, size) => {
    const out = execFileSync(tool, ["-d", "-c", "-q"], { input: buffer, maxBuffer: 1 << 30 });
    if (BigInt(out.length) !== size) throw new Error(`${tool}: got ${out.length} bytes, chunk declares ${size}`);
    return new Uint8Array(out.buffer, out.byteOffset, out.length);
  };
}
const decompressHandlers = { zstd: decompressWith("zstd"), lz4: decompressWith("lz4") };

const hex = (u8) => Buffer.from(u8.buffer, u8.byteOffset, u8.byteLength).toString("hex");
const text = (u8) => new TextDecoder().decode(u8);
const u32 = (bytes, at) => new DataView(bytes.buffer, bytes.byteOffset).getUint32(at, true);
const u64 = (bytes, at) => new DataView(bytes.buffer, bytes.byteOffset).getBigUint64(at, true);

function readable(bytes) {
  return {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
}

function compareMessages(got, want, name, how) {
  check(got.length === want.length, `${name} ${how}: ${got.length} messages, expected ${want.length}`);
  const n = Math.min(got.length, want.length);
  let bad = 0;
  for (let i = 0; i < n && bad < 5; ++i) {
    const g = got[i];
    const w = want[i];
    const same =
      g.channelId === w.channel &&
      g.sequence === w.sequence &&
      g.logTime === BigInt(w.log_time) &&
      g.publishTime === BigInt(w.log_time) &&
      hex(g.data) === w.data;
    if (!same) {
      ++bad;
      check(false, `${name} ${how}: message ${i} differs: channel ${g.channelId}/${w.channel}, sequence ` +
        `${g.sequence}/${w.sequence}, log_time ${g.logTime}/${w.log_time}, ${g.data.length} bytes`);
    }
  }
  if (bad === 0) check(true, "");
}

function compareChannels(channelsById, schemasById, want, name, how) {
  check(channelsById.size === want.channels.length, `${name} ${how}: ${channelsById.size} channels, expected ${want.channels.length}`);
  for (const wc of want.channels) {
    const c = channelsById.get(wc.id);
    check(c !== undefined, `${name} ${how}: channel ${wc.id} missing`);
    if (!c) continue;
    check(c.topic === wc.topic, `${name} ${how}: channel ${wc.id} topic ${c.topic}, expected ${wc.topic}`);
    check(c.messageEncoding === wc.message_encoding, `${name} ${how}: channel ${wc.id} encoding ${c.messageEncoding}`);
    const s = schemasById.get(c.schemaId);
    check(s !== undefined, `${name} ${how}: schema ${c.schemaId} of channel ${wc.topic} missing`);
    if (!s) continue;
    check(s.name === wc.schema_name, `${name} ${how}: schema name ${s.name}, expected ${wc.schema_name}`);
    check(s.encoding === wc.schema_encoding, `${name} ${how}: schema encoding ${s.encoding}`);
    check(text(s.data) === wc.schema_data, `${name} ${how}: schema text of ${wc.topic} differs`);
  }
}

function compareMetadata(got, want, name, how) {
  check(got.length === want.metadata.length, `${name} ${how}: ${got.length} metadata records, expected ${want.metadata.length}`);
  for (const wm of want.metadata) {
    const m = got.find((x) => x.name === wm.name);
    check(m !== undefined, `${name} ${how}: metadata ${wm.name} missing`);
    if (!m) continue;
    const entries = Object.fromEntries(m.metadata);
    check(JSON.stringify(entries) === JSON.stringify(wm.entries), `${name} ${how}: metadata ${wm.name} entries differ`);
  }
}

async function checkIndexed(bytes, want, name) {
  const reader = await McapIndexedReader.Initialize({ readable: readable(bytes), decompressHandlers });
  // Initialize checks the summary CRC when it is not 0: make sure it was not 0.
  check(reader.footer.summaryCrc !== 0, `${name}: the footer has no summary CRC`);
  compareChannels(reader.channelsById, reader.schemasById, want, name, "indexed");
  const stats = reader.statistics;
  check(stats !== undefined, `${name}: no Statistics record`);
  if (stats) {
    check(stats.messageCount === BigInt(want.messages.length), `${name}: statistics say ${stats.messageCount} messages, expected ${want.messages.length}`);
    for (const wc of want.channels) {
      const n = want.messages.filter((m) => m.channel === wc.id).length;
      check((stats.channelMessageCounts.get(wc.id) ?? 0n) === BigInt(n), `${name}: statistics count for ${wc.topic} is ${stats.channelMessageCounts.get(wc.id)}, expected ${n}`);
    }
    check(stats.chunkCount === reader.chunkIndexes.length, `${name}: statistics say ${stats.chunkCount} chunks, the index has ${reader.chunkIndexes.length}`);
    check(stats.metadataCount === want.metadata.length, `${name}: statistics say ${stats.metadataCount} metadata records`);
  }
  if (want.messages.length > 0) check(reader.chunkIndexes.length > 1, `${name}: expected several chunks, got ${reader.chunkIndexes.length}`);

  for (const ci of reader.chunkIndexes) {
    check(ci.compression === want.compression, `${name}: chunk at ${ci.chunkStartOffset} compression "${ci.compression}", expected "${want.compression}"`);
    // The chunk's own CRC field must be set, so validateCrcs below really checks something.
    const at = Number(ci.chunkStartOffset);
    check(bytes[at] === 0x06, `${name}: no Chunk record at ${at}`);
    check(u32(bytes, at + 9 + 24) !== 0, `${name}: chunk at ${at} has no CRC`);
  }

  const got = [];
  for await (const m of reader.readMessages({ validateCrcs: true })) got.push(m);
  compareMessages(got, want.messages, name, "indexed");

  // A time window and a topic filter, answered through the chunk and message indexes.
  if (want.messages.length > 10) {
    const lo = BigInt(want.messages[3].log_time);
    const hi = BigInt(want.messages[want.messages.length - 4].log_time);
    const topic = want.channels[0];
    const expected = want.messages.filter((m) => m.channel === topic.id && BigInt(m.log_time) >= lo && BigInt(m.log_time) <= hi);
    const window = [];
    for await (const m of reader.readMessages({ startTime: lo, endTime: hi, topics: [topic.topic], validateCrcs: true })) window.push(m);
    compareMessages(window, expected, name, "indexed window");
  }

  const meta = [];
  for await (const m of reader.readMetadata()) meta.push(m);
  compareMetadata(meta, want, name, "indexed");

  // The Data End CRC, which neither reader checks: CRC-32 of every byte before the Data End record.
  const dataEnd = Number(reader.dataEndOffset);
  check(bytes[dataEnd] === 0x0f && u64(bytes, dataEnd + 1) === 4n, `${name}: no Data End record at ${dataEnd}`);
  const stored = u32(bytes, dataEnd + 9);
  const computed = crc32(bytes.subarray(0, dataEnd));
  check(stored !== 0, `${name}: Data End holds no CRC`);
  check(stored === computed, `${name}: Data End CRC ${stored.toString(16)}, the data section gives ${computed.toString(16)}`);
  check(reader.dataSectionCrc === stored, `${name}: the reader saw Data End CRC ${reader.dataSectionCrc}`);
  return reader;
}

function checkStream(bytes, want, name) {
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true, includeChunks: true });
  // Feed it in pieces, as a stream would arrive.
  for (let at = 0; at < bytes.length; at += 4099) reader.append(bytes.subarray(at, Math.min(bytes.length, at + 4099)));
  const messages = [];
  const channels = new Map();
  const schemas = new Map();
  const metadata = [];
  let chunks = 0;
  let sawDataEnd = false;
  let sawFooter = false;
  for (let r; (r = reader.nextRecord()); ) {
    switch (r.type) {
      case "Message": messages.push(r); break;
      case "Channel": channels.set(r.id, r); break;
      case "Schema": schemas.set(r.id, r); break;
      case "Metadata": metadata.push(r); break;
      case "Chunk": ++chunks; check(r.uncompressedCrc !== 0, `${name} stream: a chunk without CRC`); break;
      case "DataEnd": sawDataEnd = true; break;
      case "Footer": sawFooter = true; break;
      default: break;
    }
  }
  check(reader.done(), `${name} stream: the reader did not reach the end of a valid file`);
  check(sawDataEnd && sawFooter, `${name} stream: Data End or Footer missing`);
  if (want.messages.length > 0) check(chunks > 1, `${name} stream: expected several chunks, got ${chunks}`);
  compareChannels(channels, schemas, want, name, "stream");
  compareMetadata(metadata, want, name, "stream");
  // File order is write order.
  compareMessages(messages, want.messages, name, "stream");
}

async function checkCorruptionIsCaught(bytes, name) {
  // Negative control: with one flipped byte inside the first chunk's records, @mcap/core must
  // reject the chunk, which shows the CRC checks above were really made.
  const reader = await McapIndexedReader.Initialize({ readable: readable(bytes), decompressHandlers });
  const ci = reader.chunkIndexes[0];
  const at = Number(ci.chunkStartOffset) + 9 + 8 + 8 + 8 + 4 + 4 + ci.compression.length + 8 + 40;
  const damaged = Uint8Array.from(bytes);
  damaged[at] ^= 0x5a;
  let threw = false;
  try {
    const r = await McapIndexedReader.Initialize({ readable: readable(damaged), decompressHandlers });
    for await (const _ of r.readMessages({ validateCrcs: true })) { /* drain */ }
  } catch (e) {
    threw = /crc|CRC|decompress|lz4|zstd/i.test(String(e.message ?? e));
  }
  check(threw, `${name}: a flipped byte in a chunk was not detected`);
}

const expected = JSON.parse(readFileSync(path.join(dir, "expected.json"), "utf8"));
for (const want of expected) {
  const name = want.file;
  const bytes = new Uint8Array(readFileSync(path.join(dir, name)));
  try {
    await checkIndexed(bytes, want, name);
    checkStream(bytes, want, name);
    if (want.compression === "" && want.messages.length > 0) await checkCorruptionIsCaught(bytes, name);
    console.log(`ok: ${name}: ${want.messages.length} messages, ${want.channels.length} channels, compression "${want.compression}"`);
  } catch (e) {
    ++failures;
    console.error(`FAIL: ${name}: @mcap/core threw: ${e.stack ?? e}`);
  }
}
console.log(`${checks} checks, ${failures} failures`);
process.exit(failures === 0 ? 0 : 1);
