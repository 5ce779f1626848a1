#include "framework/dds/dds_reader.h"

#include <atomic>
#include <cstdio>
#include <deque>
#include <map>
#include <mutex>

#include "framework/dds/entities.h"
#include "framework/dds/idl.h"
#include "framework/dds/sertype.h"
#include "framework/dds/take_cdr.h"
#include "framework/dds/topic_name.h"

namespace cohort::dds {
namespace {

/// Samples a channel queues between two ticks; beyond it the oldest are superseded.
constexpr std::size_t kQueueLimit = 64;

struct Received {
  ddsi_serdata* data;
  dds_instance_handle_t publication;
};

/// One liveliness status change, as Cyclone's listener reports it.
struct LivelinessEvent {
  dds_instance_handle_t publication;
  std::int32_t alive_change;
  std::int32_t not_alive_change;
};

/// The component of channel "component.port": the name of a writer without a process name.
std::string producer_of(const std::string& channel) {
  return channel.substr(0, channel.find('.'));
}

}  // namespace

/// What a matched writer's user data says, looked up once.
struct DdsReader::WriterInfo {
  bool agrees = true;   // its IDL hash is the channel's, or it carries none
  std::string process;  // its process, or "" when it names none
};

struct DdsReader::Channel {
  // Loop thread only.
  Stats stats;
  Inlet* inlet = nullptr;
  std::uint64_t hash = 0;
  std::unique_ptr<Slot> scratch;  // decode target, so a bad sample leaves the inlet alone
  std::map<dds_instance_handle_t, WriterInfo> writers;  // publication -> its user data
  dds_entity_t topic = 0;
  dds_entity_t reader = 0;
  const ddsi_sertype* sertype = nullptr;
  // Shared with Cyclone's listener threads.
  Wakeup* wakeup = nullptr;
  std::mutex mutex;
  std::deque<Received> queue;
  std::vector<LivelinessEvent> liveliness;
  std::uint64_t superseded = 0;
  std::atomic<std::uint32_t> alive{0};
  std::atomic<std::uint32_t> incompatible{0};
  bool incompatible_reported = false;  // loop thread
  DdsQos qos;

  ~Channel() {
    for (Received& r : queue) ddsi_serdata_unref(r.data);
  }
};

namespace {

// Listener callbacks, on Cyclone's threads: take and queue, nothing else.
void on_data_available(dds_entity_t reader, void* arg) {
  auto* c = static_cast<DdsReader::Channel*>(arg);
  // A full queue supersedes its oldest sample: the loop reads the latest.
  const bool any = take_all_cdr(reader, c->mutex, [c](ddsi_serdata* data, const dds_sample_info_t& info) {
    if (c->queue.size() >= kQueueLimit) {
      ddsi_serdata_unref(c->queue.front().data);
      c->queue.pop_front();
      ++c->superseded;
    }
    c->queue.push_back({data, info.publication_handle});
    return true;
  });
  if (any) c->wakeup->notify();
}

void on_liveliness_changed(dds_entity_t, const dds_liveliness_changed_status_t status, void* arg) {
  auto* c = static_cast<DdsReader::Channel*>(arg);
  c->alive.store(status.alive_count, std::memory_order_relaxed);
  std::lock_guard<std::mutex> lock(c->mutex);
  c->liveliness.push_back(
      {status.last_publication_handle, status.alive_count_change, status.not_alive_count_change});
}

void on_requested_incompatible_qos(dds_entity_t, const dds_requested_incompatible_qos_status_t status,
                                   void* arg) {
  static_cast<DdsReader::Channel*>(arg)->incompatible.store(status.total_count, std::memory_order_relaxed);
}

std::string qos_text(const DdsQos& q) {
  return std::string(q.reliable ? "reliable" : "best effort") +
         (q.transient_local ? ", transient-local" : "");
}

}  // namespace

namespace {

DdsReader::Note or_stderr(DdsReader::Note note) {
  if (note) return note;
  return [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
}

}  // namespace

DdsReader::DdsReader(DdsParticipant& participant, Warn warn, Note note)
    : participant_(participant),
      warn_(std::move(warn)),
      presence_(or_stderr(std::move(note))),
      wakeup_(std::make_unique<Wakeup>()) {
  if (!warn_) warn_ = [](const std::string& m) { std::fprintf(stderr, "warning: %s\n", m.c_str()); };
}

DdsReader::~DdsReader() {
  for (auto& c : channels_) {
    dds_delete(c->reader);  // waits for a listener call in progress
    dds_delete(c->topic);
  }
}

void DdsReader::feed(Inlet& inlet) {
  feed(inlet, dds_qos(inlet.staged->type->delivery));
}

void DdsReader::feed(Inlet& inlet, const DdsQos& q) {
  const MsgType* type = inlet.staged->type;
  auto c = std::make_unique<Channel>();
  c->stats.channel = inlet.topic;
  c->stats.dds_topic = dds_topic_name(inlet.topic);
  c->inlet = &inlet;
  c->hash = idl_hash(*type);
  c->scratch = type->make_slot(type);
  c->wakeup = wakeup_.get();
  c->qos = q;
  c->topic = create_topic(participant_.entity(), c->stats.dds_topic, type->name, type, &c->sertype);
  dds_qos_t* qos = new_qos(q, End::Reader, participant_.options().lease_s, c->hash);
  dds_listener_t* listener = dds_create_listener(c.get());
  dds_lset_data_available(listener, on_data_available);
  dds_lset_liveliness_changed(listener, on_liveliness_changed);
  dds_lset_requested_incompatible_qos(listener, on_requested_incompatible_qos);
  c->reader = dds_create_reader(participant_.entity(), c->topic, qos, listener);
  dds_delete_listener(listener);
  dds_delete_qos(qos);
  if (c->reader < 0) {
    const dds_return_t rc = c->reader;
    dds_delete(c->topic);
    checked(rc, "cannot create a DDS reader on " + c->stats.dds_topic);
  }
  channels_.push_back(std::move(c));
}

const DdsReader::WriterInfo& DdsReader::writer_info(Channel& c, std::uint64_t publication) {
  const auto handle = static_cast<dds_instance_handle_t>(publication);
  const auto known = c.writers.find(handle);
  if (known != c.writers.end()) return known->second;
  static const WriterInfo unknown;  // already gone: its samples are judged by decoding alone
  dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(c.reader, handle);
  if (!ep) return unknown;
  void* ud = nullptr;
  std::size_t size = 0;
  std::optional<std::uint64_t> theirs;
  WriterInfo info;
  if (ep->qos && dds_qget_userdata(ep->qos, &ud, &size)) {
    theirs = parse_idl_user_data(ud, size);
    info.process = parse_process_user_data(ud, size);
  }
  dds_free(ud);
  dds_builtintopic_free_endpoint(ep);
  info.agrees = !theirs || *theirs == c.hash;
  if (!info.agrees)
    warn_(idl_mismatch_warning(c.stats.dds_topic, c.inlet->staged->type->name, *theirs, c.hash));
  return c.writers.emplace(handle, std::move(info)).first->second;
}

void DdsReader::track_liveliness(Channel& c, std::int64_t now_ns) {
  std::vector<LivelinessEvent> events;
  {
    std::lock_guard<std::mutex> lock(c.mutex);
    events.swap(c.liveliness);
  }
  for (const LivelinessEvent& e : events) {
    const WriterInfo& info = writer_info(c, e.publication);
    const std::string process = info.process.empty() ? producer_of(c.stats.channel) : info.process;
    const WriterPresence::Change change = liveliness_change(e.alive_change, e.not_alive_change);
    presence_.update(e.publication, process, c.stats.dds_topic, change, now_ns);
    if (change == WriterPresence::Change::Removed) c.writers.erase(e.publication);
  }
}

void DdsReader::check_incompatible(Channel& c) {
  if (c.incompatible_reported || c.incompatible.load(std::memory_order_relaxed) == 0) return;
  c.incompatible_reported = true;
  warn_("DDS topic " + c.stats.dds_topic + ": a writer offers less than this reader asks (" +
        qos_text(c.qos) +
        "), so it is not matched and none of its samples arrive (give the producer's connections the "
        "same qos)");
}

void DdsReader::process(Channel& c, std::int64_t now_ns) {
  check_incompatible(c);
  std::deque<Received> got;
  {
    std::lock_guard<std::mutex> lock(c.mutex);
    got.swap(c.queue);
    c.stats.superseded = c.superseded;
  }
  Slot& staged = *c.inlet->staged;
  const MsgType& type = *staged.type;
  bool fresh = false;
  for (const Received& r : got) {
    if (!writer_info(c, r.publication).agrees) {
      ++c.stats.other_idl;
    } else {
      const SerializedView bytes = serdata_bytes(r.data);
      if (type.decode_cdr(bytes.data, bytes.size, c.scratch->data)) {
        type.copy(c.scratch->data, staged.data);
        ++c.stats.received;
        fresh = true;
      } else {
        ++c.stats.undecodable;
      }
    }
    ddsi_serdata_unref(r.data);
  }
  if (fresh) {
    staged.stamp_ns = now_ns;
    ++staged.seq;
  }
}

void DdsReader::advance_to(std::int64_t now_ns) {
  wakeup_->clear();
  for (auto& c : channels_) {
    track_liveliness(*c, now_ns);
    process(*c, now_ns);
  }
}

bool DdsReader::wait(std::chrono::nanoseconds timeout, std::chrono::nanoseconds spin) {
  return wakeup_->wait(timeout, spin);
}

std::vector<DdsReader::Stats> DdsReader::stats() const {
  std::vector<Stats> all;
  for (const auto& c : channels_) {
    Stats s = c->stats;
    s.refused = refused_samples(c->sertype);
    s.alive_writers = c->alive.load(std::memory_order_relaxed);
    s.incompatible = c->incompatible.load(std::memory_order_relaxed);
    dds_subscription_matched_status_t st;
    if (dds_get_subscription_matched_status(c->reader, &st) == DDS_RETCODE_OK)
      s.matched_writers = st.current_count;
    all.push_back(std::move(s));
  }
  return all;
}

}  // namespace cohort::dds
