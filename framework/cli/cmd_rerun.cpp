// cohort rerun FILE --components a,b: re-executes components on their recorded inputs and
// compares what they publish with what the recording holds.
//
// Design: the graph is rebuilt from the recording's "cohort.run" metadata (graph text, graph
// path for includes, seed, overrides; --set lines given here are applied after those, to
// rerun a modified graph on purpose). Only the named components are built into the executor,
// with the connections among them; every connection from another component into a named one
// is fed instead by a slot of our own, into which the recorded samples of that channel
// ("component.port") are decoded at their publish stamps. A sample stamped at the current tick
// is injected before the tick only when its producer stepped before the consumer in the original
// run's order (non-feedthrough first, then topological), so the consumer sees exactly what it
// saw then; otherwise it is injected before the next tick. Instance seeds derive from the graph
// seed and the instance name, so re-executed components draw the same random numbers.
// The k-th publish of every recorded output of a named component is compared with the k-th
// recorded message of its channel: stamp first, then every field (MsgType::flatten). The first
// divergence is printed as "t=... s channel=... field=... recorded=... rerun=..." (exit 1);
// otherwise "identical" (exit 0).
//
// Limits, refused with a clear error: the recording must hold every channel the named components
// read, and an input fed both by named and by recorded components (whose connection order
// would change) is not supported.
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "framework/cli/commands.h"
#include "framework/exec/executor.h"
#include "framework/graph/loader.h"
#include "framework/record/mcap_reader.h"
#include "framework/record/run_metadata.h"

namespace cohort {
namespace {

struct RerunArgs {
  std::string file;
  std::string components;         ///< comma-separated instance names
  std::vector<std::string> sets;  ///< extra overrides applied after the recorded ones
};

struct Recorded {
  std::int64_t stamp_ns = 0;
  std::vector<std::uint8_t> bytes;  ///< CDR
};

/// A connection from a recorded component into a re-executed one.
struct Feed {
  std::string topic;
  std::unique_ptr<Slot> slot;
  const std::vector<Recorded>* samples = nullptr;
  std::size_t next = 0;
  bool same_tick = false;  ///< the producer stepped before the consumer within a tick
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

struct Divergence {
  bool found = false;
  std::int64_t t_ns = 0;
  std::string channel, field, recorded, rerun;
};

int rerun(const RerunArgs& a, const Registry& reg) {
  record::McapReader reader;
  if (!reader.open(a.file)) {
    std::fprintf(stderr, "cohort rerun: error: %s\n", reader.error().c_str());
    return kBadInput;
  }
  if (!reader.issues().empty()) std::fputs(reader.issues_text().c_str(), stderr);
  const record::Metadata* meta = reader.find_metadata(record::kRunMetadataName);
  if (!meta || !meta->entries.count("graph") || !meta->entries.count("seed")) {
    std::fprintf(stderr,
                 "cohort rerun: error: %s has no '%s' metadata with the graph and seed (not recorded by "
                 "cohort run?)\n",
                 a.file.c_str(), record::kRunMetadataName);
    return kBadInput;
  }
  LoadOptions opts;
  for (const auto& [k, v] : record::run_overrides(*meta)) opts.overrides.push_back(k + "=" + v);
  for (const auto& s : a.sets) opts.overrides.push_back(s);
  try {
    opts.seed = std::stoull(meta->entries.at("seed"));
  } catch (const std::exception&) {
    std::fprintf(stderr, "cohort rerun: error: %s: bad seed '%s' in the run metadata\n", a.file.c_str(),
                 meta->entries.at("seed").c_str());
    return kBadInput;
  }
  const std::string graph_path = meta->entries.count("graph_path") ? meta->entries.at("graph_path") : a.file;
  Diagnostics diag;
  auto spec = load_graph_text(meta->entries.at("graph"), graph_path, reg, opts, diag);
  if (!spec) {
    diag.print(std::cerr);
    std::fprintf(stderr, "cohort rerun: error: the recorded graph (%s) does not load\n", graph_path.c_str());
    return kBadInput;
  }

  const auto names = split_names(a.components);
  if (names.empty()) {
    std::fprintf(stderr, "cohort rerun: error: --components names no component\n");
    return kBadInput;
  }
  std::set<std::string> named;
  for (const auto& n : names) {
    if (!spec->component(n)) {
      std::string all;
      for (const auto& c : spec->components) all += (all.empty() ? "" : ", ") + c.name;
      std::fprintf(stderr, "cohort rerun: error: the recorded graph has no component '%s' (it has: %s)\n",
                   n.c_str(), all.c_str());
      return kBadInput;
    }
    named.insert(n);
  }

  // The original schedule, for the order of producers and consumers within a tick.
  Executor full(*spec, reg);
  std::map<std::string, std::size_t> position;
  for (std::size_t k = 0; k < full.order().size(); ++k) position[full.name(full.order()[k])] = k;

  GraphSpec reduced = *spec;
  reduced.components.clear();
  reduced.connections.clear();
  for (const auto& c : spec->components)
    if (named.count(c.name)) reduced.components.push_back(c);
  std::set<std::pair<std::string, std::string>> inner_inputs, outer_inputs;
  for (const auto& c : spec->connections) {
    if (!named.count(c.to_component)) continue;
    if (named.count(c.from_component)) {
      reduced.connections.push_back(c);
      inner_inputs.insert({c.to_component, c.to_port});
    } else {
      outer_inputs.insert({c.to_component, c.to_port});
    }
  }
  for (const auto& in : inner_inputs)
    if (outer_inputs.count(in)) {
      std::fprintf(stderr,
                   "cohort rerun: error: input %s.%s is fed both by re-executed and by recorded components; "
                   "name all or none of its sources\n",
                   in.first.c_str(), in.second.c_str());
      return kBadInput;
    }
  Executor ex(reduced, reg);

  // Channels to read: those feeding the named components and those they publish.
  std::map<std::string, std::vector<Recorded>> recorded;
  for (const auto& c : spec->connections)
    if (named.count(c.to_component) && !named.count(c.from_component))
      recorded[c.from_component + "." + c.from_port];
  for (const auto& t : ex.topics())
    if (reader.find_channel(t.name)) recorded[t.name];
  record::ReadOptions ro;
  std::map<std::uint16_t, std::vector<Recorded>*> by_channel;
  for (auto& [topic, v] : recorded) {
    const record::Channel* ch = reader.find_channel(topic);
    if (!ch) {
      std::fprintf(stderr,
                   "cohort rerun: error: %s has no channel '%s', which the re-executed components read "
                   "(was it recorded with --topics?)\n",
                   a.file.c_str(), topic.c_str());
      return kBadInput;
    }
    ro.channels.push_back(ch->id);
    by_channel[ch->id] = &v;
  }
  std::uint64_t last_ns = 0;
  {
    auto cursor = reader.messages(ro);
    while (const record::Message* m = cursor.next()) {
      by_channel[m->channel_id]->push_back(
          {static_cast<std::int64_t>(m->log_time), std::vector<std::uint8_t>(m->data, m->data + m->size)});
      last_ns = std::max<std::uint64_t>(last_ns, m->log_time);
    }
  }
  if (!reader.issues().empty()) std::fputs(reader.issues_text().c_str(), stderr);

  // Feed the named components' inputs from the recording, in the original connection order.
  std::vector<Feed> feeds;
  feeds.reserve(spec->connections.size());
  for (const auto& c : spec->connections) {
    if (!named.count(c.to_component) || named.count(c.from_component)) continue;
    const int to = ex.find(c.to_component);
    const auto& ins = ex.schema(to).inputs;
    int in = -1;
    for (std::size_t i = 0; i < ins.size(); ++i)
      if (ins[i].name == c.to_port) in = static_cast<int>(i);
    Feed f;
    f.topic = c.from_component + "." + c.from_port;
    f.slot = ins[in].type->make_slot(ins[in].type);
    f.samples = &recorded.at(f.topic);
    f.same_tick = position.at(c.from_component) < position.at(c.to_component);
    ex.context(to).connect_input(in, f.slot.get());
    feeds.push_back(std::move(f));
  }

  // Compare every publish of a recorded output with the recording.
  Divergence div;
  std::map<std::string, std::size_t> seen;
  std::vector<std::string> compared;
  for (std::size_t i = 0; i < ex.topics().size(); ++i) {
    const Topic& t = ex.topics()[i];
    if (!recorded.count(t.name)) {
      std::fprintf(stderr, "warning: %s was not recorded; it is not compared\n", t.name.c_str());
      continue;
    }
    compared.push_back(t.name);
    const std::vector<Recorded>* rec = &recorded.at(t.name);
    std::size_t* k = &seen[t.name];
    ex.on_publish(static_cast<int>(i), [rec, k, &div](const Topic& topic, const Slot& s) {
      if (div.found) return;
      auto diverge = [&](std::string field, std::string r, std::string n) {
        div = {true, s.stamp_ns, topic.name, std::move(field), std::move(r), std::move(n)};
      };
      const std::size_t idx = (*k)++;
      if (idx >= rec->size()) return diverge("<message>", "none", "published");
      const Recorded& want = (*rec)[idx];
      if (want.stamp_ns != s.stamp_ns) {
        char r[32], n[32];
        std::snprintf(r, sizeof r, "%.6f", static_cast<double>(want.stamp_ns) * 1e-9);
        std::snprintf(n, sizeof n, "%.6f", static_cast<double>(s.stamp_ns) * 1e-9);
        return diverge("<stamp>", r, n);
      }
      auto decoded = topic.type->make_slot(topic.type);
      if (!topic.type->decode_cdr(want.bytes.data(), want.bytes.size(), decoded->data))
        return diverge("<message>", "undecodable", "published");
      const Fields fr = flatten(*topic.type, decoded->data), fn = flatten(*topic.type, s.data);
      for (std::size_t j = 0; j < std::min(fr.size(), fn.size()); ++j)
        if (fr[j] != fn[j]) return diverge(fr[j].first, fr[j].second, fn[j].second);
      if (fr.size() != fn.size()) diverge("<fields>", std::to_string(fr.size()), std::to_string(fn.size()));
    });
  }
  if (compared.empty()) {
    std::fprintf(stderr, "cohort rerun: error: no output of %s was recorded; nothing to compare\n",
                 a.components.c_str());
    return kBadInput;
  }

  // Run until the end of the recorded run (the graph's duration, or earlier if it was stopped).
  const double duration = spec->clock.duration_s;
  std::int64_t end_ns = static_cast<std::int64_t>(last_ns);
  if (duration > 0) end_ns = std::min<std::int64_t>(end_ns, static_cast<std::int64_t>(duration * 1e9 + 0.5));
  try {
    while (ex.now_ns() <= end_ns && !div.found) {
      const std::int64_t now = ex.now_ns();
      for (Feed& f : feeds) {
        while (f.next < f.samples->size()) {
          const Recorded& r = (*f.samples)[f.next];
          if (r.stamp_ns > now || (r.stamp_ns == now && !f.same_tick)) break;
          if (!f.slot->type->decode_cdr(r.bytes.data(), r.bytes.size(), f.slot->data))
            throw std::runtime_error("cannot decode a recorded message of " + f.topic);
          f.slot->stamp_ns = r.stamp_ns;
          ++f.slot->seq;
          ++f.next;
        }
      }
      ex.tick();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cohort rerun: error: %s\n", e.what());
    return kFailure;
  }
  // Recorded messages the rerun never published (up to where it ran).
  if (!div.found)
    for (const auto& name : compared) {
      const auto& rec = recorded.at(name);
      const std::size_t k = seen[name];
      if (k < rec.size() && rec[k].stamp_ns <= end_ns) {
        div = {true, rec[k].stamp_ns, name, "<message>", "published", "none"};
        break;
      }
    }
  if (div.found) {
    std::printf("t=%.6f s channel=%s field=%s recorded=%s rerun=%s\n", static_cast<double>(div.t_ns) * 1e-9,
                div.channel.c_str(), div.field.c_str(), div.recorded.c_str(), div.rerun.c_str());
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
