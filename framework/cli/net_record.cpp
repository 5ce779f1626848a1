#include "framework/cli/net_record.h"

#include <algorithm>

#include "framework/dds/dds_tap.h"
#include "framework/dds/discovery.h"
#include "framework/dds/participant.h"
#include "framework/dds/run_announcement.h"
#include "framework/dds/topic_name.h"
#include "framework/dds/wakeup.h"
#include "framework/record/run_metadata.h"

namespace cohort {
namespace {

/// History a recording reader keeps at least: what may arrive between two takes of Cyclone's
/// listener in a burst.
constexpr std::int32_t kReaderDepth = 64;

/// A shown process name: "process 'robot_1'" or "a process running the whole graph".
std::string process_text(const dds::RunAnnouncement& a) {
  return a.process.empty() ? "a process running the whole graph" : "process '" + a.process + "'";
}

std::string graph_of(const dds::RunAnnouncement& a) {
  const auto it = a.entries.find("graph_path");
  return it == a.entries.end() ? "?" : it->second;
}

}  // namespace

struct NetworkRecording::Channel {
  std::string channel;  // "component.port"
  const MsgType* type = nullptr;
  std::uint16_t id = 0;  // the recorder's channel
  std::unique_ptr<dds::DdsTap> tap;
};

NetworkRecording::NetworkRecording(const NetRecordArgs& args, const Registry& registry)
    : args_(args), types_(registry.message_types()), filter_(args.topics) {
  record::RecorderOptions o;
  o.max_chunk_age_s = 1.0;  // samples arrive on the wall clock: a quiet period must not hold data back
  recorder_ = std::make_unique<record::Recorder>(args.out, o);
  wakeup_ = std::make_unique<dds::Wakeup>();
  dds::DdsOptions d;
  d.domain = args.domain;
  d.network = args.network;
  participant_ = std::make_unique<dds::DdsParticipant>(d);
  discovery_ = std::make_unique<dds::TopicDiscovery>(*participant_);
  announcements_ = std::make_unique<dds::RunListener>(*participant_);
}

NetworkRecording::~NetworkRecording() {
  channels_.clear();  // the taps before the participant
}

void NetworkRecording::warn(const std::string& message) const {
  std::fprintf(stderr, "warning: record: %s\n", message.c_str());
}

void NetworkRecording::add_topic(const dds::DiscoveredWriter& w) {
  if (by_dds_topic_.count(w.topic)) return;  // known already: its tap reads every writer
  by_dds_topic_[w.topic] = nullptr;
  const std::optional<std::string> channel = dds::channel_of_dds_topic(w.topic);
  if (!channel || !filter_.matches(*channel)) return;  // not a channel (another application, cohort/run)
  const auto type = types_.find(w.type_name);
  if (type == types_.end()) {
    warn("DDS topic " + w.topic + " carries " + w.type_name +
         ", which no registered component reads or writes; it is not recorded");
    return;
  }
  auto c = std::make_unique<Channel>();
  c->channel = *channel;
  c->type = type->second;
  // What the first writer offers, so that it matches; a deeper history than it keeps costs nothing.
  dds::DdsQos q = w.qos;
  q.depth = std::max(q.depth, kReaderDepth);
  try {
    c->tap = std::make_unique<dds::DdsTap>(*participant_, w.topic, *c->type, q, *wakeup_,
                                           [this](const std::string& m) { warn(m); });
  } catch (const std::exception& e) {
    warn(std::string(e.what()) + "; it is not recorded");
    return;
  }
  c->id = recorder_->add_channel(c->channel, c->type);
  if (!args_.quiet)
    std::fprintf(stderr, "record: %s <- %s (%s)\n", c->channel.c_str(), w.topic.c_str(), w.type_name.c_str());
  by_dds_topic_[w.topic] = c.get();
  channels_.push_back(std::move(c));
}

void NetworkRecording::discover() {
  for (const dds::DiscoveredWriter& w : discovery_->take()) add_topic(w);
}

void NetworkRecording::note_announcement(const dds::RunAnnouncement& a) {
  if (!run_) {
    run_ = std::make_unique<dds::RunAnnouncement>(a);
    recorder_->add_metadata(record::Metadata{record::kRunMetadataName, a.entries});
    if (!args_.quiet)
      std::fprintf(stderr, "record: %s announced its run of %s\n", process_text(a).c_str(),
                   graph_of(a).c_str());
    return;
  }
  if (a.entries == run_->entries) {
    if (!args_.quiet)
      std::fprintf(stderr, "record: %s of the same run announced itself\n", process_text(a).c_str());
    return;
  }
  warn(process_text(a) + " announced another run (of " + graph_of(a) + "); the file's " +
       record::kRunMetadataName + " metadata describes the first one announced (of " + graph_of(*run_) + ")");
}

void NetworkRecording::take_announcements() {
  for (const dds::RunAnnouncement& a : announcements_->take()) note_announcement(a);
}

void NetworkRecording::drain() {
  for (const auto& c : channels_) {
    const std::uint16_t id = c->id;
    c->tap->drain([&](const void* msg, std::int64_t source_ns) { recorder_->push(id, source_ns, msg); });
  }
}

void NetworkRecording::poll(std::chrono::milliseconds wait) {
  wakeup_->wait(wait);
  wakeup_->clear();  // before taking: what arrives after is taken next time
  drain();
  const auto now = std::chrono::steady_clock::now();
  if (now < next_discovery_) return;
  next_discovery_ = now + std::chrono::milliseconds(50);
  discover();
  take_announcements();
}

bool NetworkRecording::finish(std::FILE* err) {
  if (finished_) return true;
  finished_ = true;
  drain();
  take_announcements();
  if (!run_ && !args_.quiet)
    std::fprintf(err,
                 "note: record: no cohort process announced its run, so %s has no %s metadata (cohort rerun "
                 "needs it)\n",
                 args_.out.c_str(), record::kRunMetadataName);
  const record::RecordSummary s = recorder_->finish();
  if (!s.ok()) {
    std::fprintf(err, "cohort record: error: %s\n", s.error.c_str());
    return false;
  }
  for (const auto& c : channels_) {
    const dds::DdsTap::Stats t = c->tap->stats();
    const std::uint64_t full = s.channels.at(c->id - 1u).dropped;
    if (t.dropped() + full > 0)
      std::fprintf(
          err,
          "warning: record: %s (%s): %llu samples dropped (%llu did not decode, %llu had another "
          "encapsulation, %llu came from a writer of another IDL, %llu overflowed the reader, %llu the "
          "file's queue)\n",
          c->channel.c_str(), c->tap->dds_topic().c_str(),
          static_cast<unsigned long long>(t.dropped() + full), static_cast<unsigned long long>(t.undecodable),
          static_cast<unsigned long long>(t.refused), static_cast<unsigned long long>(t.other_idl),
          static_cast<unsigned long long>(t.overflowed), static_cast<unsigned long long>(full));
    if (!args_.quiet)
      std::fprintf(err, "record: %s <- %s: %llu received\n", c->channel.c_str(), c->tap->dds_topic().c_str(),
                   static_cast<unsigned long long>(t.received));
  }
  if (!args_.quiet)
    std::fprintf(err, "recorded %llu messages on %zu channels to %s (%.1f MB)\n",
                 static_cast<unsigned long long>(s.written), s.channels.size(), args_.out.c_str(),
                 static_cast<double>(s.bytes) / 1e6);
  return true;
}

}  // namespace cohort
