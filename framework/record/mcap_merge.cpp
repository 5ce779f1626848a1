#include "framework/record/mcap_merge.h"

#include <filesystem>
#include <map>
#include <memory>
#include <queue>
#include <tuple>

#include "framework/record/mcap_reader.h"
#include "framework/record/recorder.h"
#include "framework/record/run_metadata.h"

namespace cohort::record {
namespace {

/// One input file and where its messages stand.
struct Input {
  std::string path;
  McapReader reader;
  std::unique_ptr<MessageCursor> cursor;
  const Message* current = nullptr;                   // the next message to write, or null at the end
  std::map<std::uint16_t, std::uint16_t> channel_of;  // its channel id -> the output's
};

/// The output's schemas and channels, each once.
class Channels {
 public:
  explicit Channels(McapWriter& w) : writer_(w) {}

  /// Maps every channel of `in` to an output channel, adding what is new.
  void add(Input& in) {
    const auto& schemas = in.reader.schemas();
    for (const auto& [id, ch] : in.reader.channels()) {
      const auto s = schemas.find(ch.schema_id);
      const Schema none;
      const Schema& schema = s == schemas.end() ? none : s->second;
      const auto known = topics_.find(ch.topic);
      if (known == topics_.end()) {
        const std::uint16_t sid = schema.name.empty() && schema.data.empty() ? 0 : schema_id(schema);
        const std::uint16_t out = writer_.add_channel(sid, ch.topic, ch.message_encoding, ch.metadata);
        topics_[ch.topic] = {out, schema.name, schema.encoding, schema.data, ch.message_encoding, in.path};
        in.channel_of[id] = out;
        continue;
      }
      const Known& k = known->second;
      if (std::tie(k.schema, k.schema_encoding, k.schema_data, k.message_encoding) !=
          std::tie(schema.name, schema.encoding, schema.data, ch.message_encoding))
        throw RecordError(in.path + ": channel " + ch.topic + " has schema '" + schema.name + "' (" +
                          ch.message_encoding + "), but in " + k.first_file + " '" + k.schema + "' (" +
                          k.message_encoding + "): they cannot be merged");
      in.channel_of[id] = k.id;
    }
  }
  std::size_t size() const { return topics_.size(); }

 private:
  struct Known {
    std::uint16_t id;
    std::string schema, schema_encoding, schema_data, message_encoding, first_file;
  };
  std::uint16_t schema_id(const Schema& s) {
    const auto key = std::make_tuple(s.name, s.encoding, s.data);
    const auto it = schemas_.find(key);
    if (it != schemas_.end()) return it->second;
    return schemas_[key] = writer_.add_schema(s.name, s.encoding, s.data);
  }

  McapWriter& writer_;
  std::map<std::tuple<std::string, std::string, std::string>, std::uint16_t> schemas_;
  std::map<std::string, Known> topics_;
};

std::vector<std::unique_ptr<Input>> open_inputs(const std::vector<std::string>& paths,
                                                const std::string& output,
                                                std::vector<std::string>& warnings) {
  std::vector<std::unique_ptr<Input>> inputs;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (std::filesystem::equivalent(p, output, ec))
      throw RecordError(output + ": is also an input; write the merge to another file");
    auto in = std::make_unique<Input>();
    in->path = p;
    if (!in->reader.open(p)) throw RecordError(p + ": " + in->reader.error());
    for (const Issue& i : in->reader.issues()) warnings.push_back(p + ": " + i.text);
    inputs.push_back(std::move(in));
  }
  return inputs;
}

/// Each name once, the first input's; "cohort.run" without the process it was recorded in.
void merge_metadata(const std::vector<std::unique_ptr<Input>>& inputs, McapWriter& writer) {
  std::map<std::string, bool> seen;
  for (const auto& in : inputs)
    for (Metadata m : in->reader.metadata()) {
      if (seen[m.name]) continue;
      seen[m.name] = true;
      if (m.name == kRunMetadataName) m.entries.erase("process");
      writer.add_metadata(m);
    }
}

/// Writes every message of every input in log-time order (input order among equal times).
std::uint64_t merge_messages(std::vector<std::unique_ptr<Input>>& inputs, McapWriter& writer) {
  using Next = std::pair<std::uint64_t, std::size_t>;  // log time, input
  std::priority_queue<Next, std::vector<Next>, std::greater<Next>> order;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    Input& in = *inputs[i];
    in.cursor = std::make_unique<MessageCursor>(in.reader.messages());
    if ((in.current = in.cursor->next())) order.push({in.current->log_time, i});
  }
  std::uint64_t written = 0;
  while (!order.empty()) {
    const std::size_t i = order.top().second;
    order.pop();
    Input& in = *inputs[i];
    const Message& m = *in.current;
    writer.write(in.channel_of.at(m.channel_id), m.log_time, m.publish_time, m.data, m.size);
    ++written;
    if ((in.current = in.cursor->next())) order.push({in.current->log_time, i});
  }
  return written;
}

}  // namespace

MergeSummary merge_recordings(const std::vector<std::string>& inputs, const std::string& output) {
  MergeSummary summary;
  std::vector<std::unique_ptr<Input>> in = open_inputs(inputs, output, summary.warnings);
  McapWriter writer(output, RecorderOptions{}.writer);
  Channels channels(writer);
  for (auto& i : in) channels.add(*i);
  merge_metadata(in, writer);
  summary.messages = merge_messages(in, writer);
  writer.finish();
  summary.channels = channels.size();
  return summary;
}

}  // namespace cohort::record
