// cohort rerun FILE --components a,b: re-executes components on their recorded inputs and
// compares what they publish with what the recording holds.
//
// Design: the graph is rebuilt from the recording's "cohort.run" metadata (graph text, graph
// path for includes, seed, overrides; --set lines given here are applied after those, to
// rerun a modified graph on purpose). Only the named components are built into the executor,
// with the connections among them; every connection from another component into a named one
// becomes an external channel of the executor, provided from the recording by a ReplaySource
// (framework/record/replay_source.h) at the recorded publish stamps. Each such producer keeps
// the place it had in the original tick (its feedthrough and its position in file order:
// ExternalSpec), so a consumer sees exactly what it saw then (framework/core/io.h). Instance
// seeds derive from the graph seed and the instance name, so re-executed components draw the
// same random numbers. The k-th publish of every recorded output of a named component is
// compared with the k-th recorded message of its channel: stamp first, then every field
// (MsgType::flatten). The first divergence is printed as "t=... s channel=... field=...
// recorded=... rerun=..." (exit 1); otherwise "identical" (exit 0).
//
// Limits, refused with a clear error: the recording must hold every channel the named components
// read, and an input fed both by named and by recorded components (whose connection order
// would change) is not supported.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "framework/cli/commands.h"
#include "framework/cli/load.h"
#include "framework/cli/run_support.h"
#include "framework/exec/executor.h"
#include "framework/graph/loader.h"
#include "framework/record/mcap_reader.h"
#include "framework/record/open_or_report.h"
#include "framework/record/replay_source.h"
#include "framework/record/run_metadata.h"

namespace cohort {
namespace {

constexpr const char* kCommand = "cohort rerun";

struct RerunArgs {
  std::string file;
  std::string components;         ///< comma-separated instance names
  std::vector<std::string> sets;  ///< extra overrides applied after the recorded ones
};

using Fields = std::vector<std::pair<std::string, std::string>>;

Fields flatten(const MsgType& type, const void* msg) {
  Fields f;
  type.flatten(
      msg, &f,
      [](void* c, const std::string& name, double v) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        static_cast<Fields*>(c)->emplace_back(name, buf);
      },
      [](void* c, const std::string& name, std::string_view v) {
        static_cast<Fields*>(c)->emplace_back(name, std::string(v));
      });
  return f;
}

std::vector<std::string> split_names(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto a = item.find_first_not_of(" \t"), b = item.find_last_not_of(" \t");
    if (a != std::string::npos) out.push_back(item.substr(a, b - a + 1));
  }
  return out;
}

std::string seconds_text(std::int64_t ns) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6f", static_cast<double>(ns) * 1e-9);
  return b;
}

/// The components named by --components, each checked against the graph.
std::optional<std::set<std::string>> named_components(const RerunArgs& a, const GraphSpec& spec) {
  const auto names = split_names(a.components);
  if (names.empty()) {
    std::fprintf(stderr, "%s: error: --components names no component\n", kCommand);
    return std::nullopt;
  }
  std::set<std::string> named;
  for (const auto& n : names) {
    if (!spec.component(n)) {
      std::string all;
      for (const auto& c : spec.components) all += (all.empty() ? "" : ", ") + c.name;
      std::fprintf(stderr, "%s: error: the recorded graph has no component '%s' (it has: %s)\n", kCommand,
                   n.c_str(), all.c_str());
      return std::nullopt;
    }
    named.insert(n);
  }
  return named;
}

/// Refuses an input fed both by named and by recorded components: wired apart, their
/// connections would change order.
bool mixed_inputs_refused(const GraphSpec& spec, const std::set<std::string>& named) {
  std::set<std::pair<std::string, std::string>> inner, outer;
  for (const auto& c : spec.connections)
    if (named.count(c.to_component))
      (named.count(c.from_component) ? inner : outer).insert({c.to_component, c.to_port});
  for (const auto& in : inner)
    if (outer.count(in)) {
      std::fprintf(
          stderr,
          "%s: error: input %s.%s is fed both by re-executed and by recorded components; name all or "
          "none of its sources\n",
          kCommand, in.first.c_str(), in.second.c_str());
      return true;
    }
  return false;
}

/// The named components alone. Every connection into them from another component reads an
/// external channel instead, whose producer keeps its place in the original tick.
GraphSpec reduced_graph(const GraphSpec& spec, const std::set<std::string>& named, const Registry& reg) {
  GraphSpec reduced = spec;
  reduced.components.clear();
  reduced.connections.clear();
  std::map<std::string, std::size_t> position;  // producer -> named components before it
  for (const auto& c : spec.components) {
    position[c.name] = reduced.components.size();
    if (named.count(c.name)) reduced.components.push_back(c);
  }
  std::set<std::string> listed;
  for (const auto& c : spec.connections) {
    if (!named.count(c.to_component)) continue;
    if (named.count(c.from_component)) {
      reduced.connections.push_back(c);
      continue;
    }
    const ComponentSchema& producer = reg.schema(spec.component(c.from_component)->type);
    const std::string topic = c.from_component + "." + c.from_port;
    if (listed.insert(topic).second) {
      ExternalSpec x;
      x.topic = topic;
      x.type = producer.output(c.from_port)->type;
      x.loc = c.loc;
      x.feedthrough = producer.feedthrough;
      x.position = position.at(c.from_component);
      reduced.external.push_back(x);
    }
    reduced.external_connections.push_back(c);
  }
  return reduced;
}

/// Compares every publish of the re-executed components' recorded outputs with the recording
/// and stops the run at the first difference.
class Comparator final : public Sink {
 public:
  struct Divergence {
    std::int64_t t_ns = 0;
    std::string channel, field, recorded, rerun;
  };

  /// Reads the recorded messages of `topics` (all must be channels of the recording).
  Comparator(record::McapReader& reader, const std::vector<Topic>& topics);
  void on_subscribe(const Topic& topic) override { seen_[topic.name] = 0; }
  void on_sample(const Topic& topic, const Slot& s) override;
  /// After the run up to end_ns: a recorded message the rerun never published is a divergence.
  void check_unpublished(std::int64_t end_ns);
  const std::atomic<bool>* found() const { return &found_; }
  const std::optional<Divergence>& divergence() const { return div_; }

 private:
  struct Recorded {
    std::int64_t stamp_ns = 0;
    std::vector<std::uint8_t> bytes;  ///< CDR
  };
  void diverge(Divergence d);
  std::map<std::string, std::vector<Recorded>> recorded_;
  std::map<std::string, std::size_t> seen_;
  std::optional<Divergence> div_;
  std::atomic<bool> found_{false};
};

Comparator::Comparator(record::McapReader& reader, const std::vector<Topic>& topics) {
  record::ReadOptions ro;
  std::map<std::uint16_t, std::vector<Recorded>*> by_channel;
  for (const Topic& t : topics) {
    const record::Channel* ch = reader.find_channel(t.name);
    ro.channels.push_back(ch->id);
    by_channel[ch->id] = &recorded_[t.name];
  }
  auto cursor = reader.messages(ro);
  while (const record::Message* m = cursor.next())
    by_channel[m->channel_id]->push_back(
        {static_cast<std::int64_t>(m->log_time), std::vector<std::uint8_t>(m->data, m->data + m->size)});
}

void Comparator::diverge(Divergence d) {
  div_ = std::move(d);
  found_.store(true);
}

void Comparator::on_sample(const Topic& topic, const Slot& s) {
  if (div_) return;
  const std::vector<Recorded>& rec = recorded_.at(topic.name);
  const std::size_t idx = seen_[topic.name]++;
  if (idx >= rec.size()) return diverge({s.stamp_ns, topic.name, "<message>", "none", "published"});
  const Recorded& want = rec[idx];
  if (want.stamp_ns != s.stamp_ns)
    return diverge(
        {s.stamp_ns, topic.name, "<stamp>", seconds_text(want.stamp_ns), seconds_text(s.stamp_ns)});
  auto decoded = topic.type->make_slot(topic.type);
  if (!topic.type->decode_cdr(want.bytes.data(), want.bytes.size(), decoded->data))
    return diverge({s.stamp_ns, topic.name, "<message>", "undecodable", "published"});
  const Fields fr = flatten(*topic.type, decoded->data), fn = flatten(*topic.type, s.data);
  for (std::size_t j = 0; j < std::min(fr.size(), fn.size()); ++j)
    if (fr[j] != fn[j]) return diverge({s.stamp_ns, topic.name, fr[j].first, fr[j].second, fn[j].second});
  if (fr.size() != fn.size())
    diverge({s.stamp_ns, topic.name, "<fields>", std::to_string(fr.size()), std::to_string(fn.size())});
}

void Comparator::check_unpublished(std::int64_t end_ns) {
  if (div_) return;
  for (const auto& [name, rec] : recorded_) {
    const std::size_t k = seen_[name];
    if (k < rec.size() && rec[k].stamp_ns <= end_ns)
      return diverge({rec[k].stamp_ns, name, "<message>", "published", "none"});
  }
}

/// The re-executed components' topics that the recording holds (the others are not compared).
std::vector<Topic> compared_topics(const Executor& ex, const record::McapReader& reader) {
  std::vector<Topic> compared;
  for (const Topic& t : ex.topics()) {
    if (reader.find_channel(t.name))
      compared.push_back(t);
    else
      std::fprintf(stderr, "warning: %s was not recorded; it is not compared\n", t.name.c_str());
  }
  return compared;
}

/// Feeds every external channel of `ex` from the recording; false (after saying which) when one
/// is missing.
bool feed_inputs(const RerunArgs& a, Executor& ex, record::ReplaySource& source) {
  for (Inlet* in : ex.inlets())
    if (!source.feed(*in)) {
      std::fprintf(
          stderr,
          "%s: error: %s has no channel '%s', which the re-executed components read (was it recorded "
          "with --topics?)\n",
          kCommand, a.file.c_str(), in->topic.c_str());
      return false;
    }
  return true;
}

int rerun(const RerunArgs& a, const Registry& reg) {
  record::McapReader reader;
  if (!record::open_or_report(a.file, reader, "rerun")) return kBadInput;
  const std::size_t reported = reader.issues().size();
  const auto spec = recorded_graph(reader, a.file, reg, a.sets, kCommand);
  if (!spec) return kBadInput;
  const auto named = named_components(a, *spec);
  if (!named || mixed_inputs_refused(*spec, *named)) return kBadInput;

  Executor ex(reduced_graph(*spec, *named, reg), reg);
  record::ReplaySource source(reader, 0);
  if (!feed_inputs(a, ex, source)) return kBadInput;
  ex.add_source(source);
  const std::vector<Topic> compared = compared_topics(ex, reader);
  if (compared.empty()) {
    std::fprintf(stderr, "%s: error: no output of %s was recorded; nothing to compare\n", kCommand,
                 a.components.c_str());
    return kBadInput;
  }
  Comparator cmp(reader, compared);
  for (const Topic& t : compared) ex.subscribe(t.index, cmp);

  // Until the end of the recorded run (the graph's duration, or earlier if it was stopped).
  std::int64_t end_ns = static_cast<std::int64_t>(reader.statistics().message_end_time);
  if (spec->clock.duration_s > 0)
    end_ns = std::min<std::int64_t>(end_ns, static_cast<std::int64_t>(spec->clock.duration_s * 1e9 + 0.5));
  source.start(0, end_ns);
  RunOptions ro;
  ro.end_ns = end_ns;
  ro.stop = cmp.found();
  RunDisplay display;
  display.command = kCommand;
  display.progress = false;
  display.quiet = true;
  if (!run_graph(ex, ro, display, nullptr)) return kFailure;
  record::report_issues(reader, reported);
  cmp.check_unpublished(end_ns);
  if (const auto& d = cmp.divergence()) {
    std::printf("t=%.6f s channel=%s field=%s recorded=%s rerun=%s\n", static_cast<double>(d->t_ns) * 1e-9,
                d->channel.c_str(), d->field.c_str(), d->recorded.c_str(), d->rerun.c_str());
    return kFailure;
  }
  std::printf("identical\n");
  return kOk;
}

}  // namespace

void add_rerun_command(CLI::App& app, const Registry& reg, int& exit_code) {
  auto a = std::make_shared<RerunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "rerun", "Re-execute components on their recorded inputs and compare with their recorded outputs");
  cmd->add_option("file", a->file, "MCAP recording made by cohort run --record")->required();
  cmd->add_option("--components", a->components, "comma-separated instance names to re-execute")->required();
  cmd->add_option("--set", a->sets, "component.param=value applied after the recorded overrides");
  cmd->callback([a, &reg, &exit_code] { exit_code = rerun(*a, reg); });
}

}  // namespace cohort
