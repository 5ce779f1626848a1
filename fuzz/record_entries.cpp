// The recording entries: an MCAP file, and the CDR bytes of one message.
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "framework/core/msg_type.h"
#include "framework/record/mcap_reader.h"
#include "fuzz/entries.h"
#include "fuzz/mcap_uses.h"
#include "tools/report/formation_report.h"
#include "tools/report/formation_series.h"
#include "tools/report/known_types.h"
#include "tools/report/run_data.h"

namespace cohort::fuzz {
namespace {

/// Every message type a built-in component reads or writes, by IDL name.
const report::MsgTypes& types() {
  return report::registered_types();
}

/// Decodes `bytes` as `type`; when that succeeds, the message encodes to bytes that decode to an
/// equal message, and encoding is canonical (the second encoding equals the first).
void decode_and_reencode(const MsgType* type, const std::uint8_t* bytes, std::size_t size) {
  const auto msg = type->make_slot(type);
  if (!type->decode_cdr(bytes, size, msg->data)) return;
  std::vector<std::uint8_t> again;
  type->encode_cdr(msg->data, again);
  const auto back = type->make_slot(type);
  check(type->decode_cdr(again.data(), again.size(), back->data),
        "a decoded message does not decode once re-encoded");
  check(type->equal(msg->data, back->data), "a decoded message changes when re-encoded and decoded");
  std::vector<std::uint8_t> third;
  type->encode_cdr(back->data, third);
  check(third == again, "re-encoding a message is not canonical");
}

/// What `cohort metrics` makes of the recording (its JSON, thrown away).
void formation_metrics(record::McapReader& reader) {
  static std::FILE* null = std::fopen("/dev/null", "w");
  const report::RunData run = report::load_run(reader, false, null);
  const report::MetricsSettings settings;
  (void)report::report_json(
      report::formation_report(run, report::formation_series(run, settings.min_speed), settings));
}

}  // namespace

void mcap_file(const std::uint8_t* data, std::size_t size) {
  record::McapReader reader;
  record::ReaderOptions o;
  o.max_chunk_bytes = 16u << 20;  // what a fuzz input can hold many times over
  if (!reader.open_memory(std::vector<std::uint8_t>(data, data + size), "fuzz.mcap", o)) return;
  (void)reader.verify();
  std::map<std::uint16_t, const MsgType*> type_of;
  for (const auto& [id, ch] : reader.channels()) {
    const auto s = reader.schemas().find(ch.schema_id);
    if (s == reader.schemas().end()) continue;
    const auto t = types().find(s->second.name);
    if (t != types().end()) type_of[id] = t->second;
  }
  std::map<std::uint16_t, std::uint64_t> per_channel;
  auto cursor = reader.messages();
  while (const record::Message* m = cursor.next()) {
    ++per_channel[m->channel_id];
    const auto t = type_of.find(m->channel_id);
    if (t != type_of.end()) decode_and_reencode(t->second, m->data, m->size);
  }
  formation_metrics(reader);
  export_recording(reader, per_channel);
  replay_recording(reader);
}

void cdr_message(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  auto it = types().begin();
  std::advance(it, data[0] % types().size());
  decode_and_reencode(it->second, data + 1, size - 1);
}

}  // namespace cohort::fuzz
