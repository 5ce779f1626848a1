#include "framework/cli/dds_run.h"

#include <cstdio>
#include <map>
#include <set>

#include "framework/cli/plugins.h"
#include "framework/dds/dds_reader.h"
#include "framework/dds/dds_writer.h"
#include "framework/dds/participant.h"
#include "framework/dds/run_announcement.h"
#include "framework/graph/raw_graph.h"
#include "framework/record/run_metadata.h"

namespace cohort {
namespace {

/// The message type of input "component.port" of the raw graph, or "".
std::string input_type(const RawGraph& raw, const Registry& registry, const std::string& endpoint) {
  const std::size_t dot = endpoint.find('.');
  if (dot == std::string::npos) return "";
  for (const RawComponent& c : raw.components) {
    if (c.name.text != endpoint.substr(0, dot) || !registry.has(c.type.text)) continue;
    const PortSpec* in = registry.schema(c.type.text).input(endpoint.substr(dot + 1));
    return in ? in->type->name : "";
  }
  return "";
}

/// Notes each of ex's topics whose connections in `whole` ask for different kinds of delivery.
void note_mixed_deliveries(const GraphSpec& whole, const Executor& ex) {
  std::map<std::string, std::set<Delivery>> asked;  // topic -> what its connections ask for
  for (const auto* list : {&whole.connections, &whole.external_connections})
    for (const ConnectionSpec& c : *list) asked[c.from_component + "." + c.from_port].insert(c.delivery);
  for (const auto& [topic, kinds] : asked) {
    if (kinds.size() < 2 || ex.find_topic(topic) < 0) continue;  // not one of this process's
    std::string names;
    for (const Delivery d : kinds) names += (names.empty() ? "" : ", ") + std::string(delivery_name(d));
    std::fprintf(
        stderr, "note: dds: the connections out of %s ask for qos %s; DDS carries it as %s (the strongest)\n",
        topic.c_str(), names.c_str(), delivery_name(*kinds.rbegin()));
  }
}

}  // namespace

void add_dds_run_options(CLI::App* cmd, DdsRunArgs& a) {
  cmd->add_flag("--dds", a.on,
                "read the graph's external channels from DDS and publish every topic on DDS "
                "(topic cohort/<component>/<port>; loopback only unless --network)");
  cmd->add_option("--domain", a.domain, "with --dds or --process: DDS domain id (default 0)")
      ->check(CLI::Range(0, 232));
  cmd->add_option("--network", a.network,
                  "with --dds or --process: use this network interface instead of loopback");
  a.command = cmd;
}

ExternalChannels dds_external_channels(const std::string& graph, const Registry& registry) {
  ExternalChannels rc;
  rc.name = "the DDS bridge";
  rc.listing = "an external channel read from DDS takes its type from the inputs it feeds; connect it";
  RawGraph raw;
  Diagnostics ignored;  // the loader reads the file again and reports its errors
  read_raw_graph(graph, nullptr, raw, ignored);
  if (!raw.external.is_seq()) return rc;
  for (const YamlNode& item : raw.external.items) {
    for (const RawConnection& c : raw.connections) {
      if (c.from.text != item.text) continue;
      const std::string type = input_type(raw, registry, c.to.text);
      if (type.empty()) continue;
      rc.channels.emplace_back(item.text, type);
      break;
    }
  }
  return rc;
}

DdsBridge::DdsBridge(const DdsRunArgs& a, const std::string& process, Executor& ex, const GraphSpec& whole,
                     bool quiet) {
  dds::DdsOptions o;
  o.domain = a.domain;
  o.network = a.network;
  o.process = process;
  if (!quiet) note_mixed_deliveries(whole, ex);
  participant_ = std::make_unique<dds::DdsParticipant>(o);
  writer_ = std::make_unique<dds::DdsWriter>(
      *participant_, [&whole](const Topic& t) { return dds::dds_qos(whole.delivery_of(t.name, *t.type)); });
  ex.subscribe(*writer_, [](const Topic&) { return true; });
  reader_ = std::make_unique<dds::DdsReader>(*participant_);
  for (Inlet* in : ex.inlets())
    reader_->feed(*in, dds::dds_qos(whole.delivery_of(in->topic, *in->staged->type)));
  ex.add_source(*reader_);
}

DdsBridge::~DdsBridge() = default;

void DdsBridge::add_dropped(const Executor& ex, std::vector<std::uint64_t>& by_topic) const {
  auto add = [&](int k, std::uint64_t n) {
    if (k >= 0 && static_cast<std::size_t>(k) < by_topic.size()) by_topic[static_cast<std::size_t>(k)] += n;
  };
  for (const auto& s : writer_->stats()) add(ex.find_topic(s.channel), s.failed);
  for (const auto& s : reader_->stats())
    for (const Topic& t : ex.external_topics())
      if (t.name == s.channel) add(t.index, s.dropped());
}

dds::RunAnnouncement run_announcement(const GraphSpec& spec,
                                      const std::map<std::string, std::string>& overrides,
                                      const std::string& process) {
  dds::RunAnnouncement a;
  a.process = process;
  a.files = spec.files;
  a.entries = record::run_metadata(spec.file, spec.source_text, spec.clock.seed, overrides).entries;
  add_plugin_metadata(a.entries);
  return a;
}

void DdsBridge::announce(const dds::RunAnnouncement& announcement) {
  announcer_ = std::make_unique<dds::RunAnnouncer>(*participant_, announcement);
}

void DdsBridge::report(bool quiet) const {
  for (const auto& s : reader_->stats()) {
    if (s.dropped() > 0)
      std::fprintf(stderr,
                   "warning: dds: %s (%s): %llu samples dropped (%llu did not decode, %llu had another "
                   "encapsulation, %llu came from a writer of another IDL)\n",
                   s.channel.c_str(), s.dds_topic.c_str(), static_cast<unsigned long long>(s.dropped()),
                   static_cast<unsigned long long>(s.undecodable), static_cast<unsigned long long>(s.refused),
                   static_cast<unsigned long long>(s.other_idl));
    if (!quiet)
      std::fprintf(stderr, "dds: %s <- %s: %llu received, %llu superseded, %u writers alive\n",
                   s.channel.c_str(), s.dds_topic.c_str(), static_cast<unsigned long long>(s.received),
                   static_cast<unsigned long long>(s.superseded), s.alive_writers);
  }
  for (const auto& p : reader_->presence())
    std::fprintf(stderr, "dds: %s was gone %u time%s and came back %u time%s\n", p.process.c_str(), p.gone,
                 p.gone == 1 ? "" : "s", p.back, p.back == 1 ? "" : "s");
  unsigned long long written = 0, topics = 0;
  for (const auto& s : writer_->stats()) {
    if (s.failed > 0)
      std::fprintf(stderr, "warning: dds: %s (%s): %llu writes failed\n", s.channel.c_str(),
                   s.dds_topic.c_str(), static_cast<unsigned long long>(s.failed));
    written += s.written;
    ++topics;
  }
  if (!quiet) std::fprintf(stderr, "dds: %llu samples written on %llu topics\n", written, topics);
}

}  // namespace cohort
