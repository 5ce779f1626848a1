// LockstepLink: its endpoints and the samples and statuses it writes.
#include <dds/ddsi/ddsi_serdata.h>

#include <stdexcept>

#include "framework/dds/entities.h"
#include "framework/dds/idl.h"
#include "framework/dds/lockstep_link_impl.h"
#include "framework/dds/sertype.h"
#include "framework/dds/topic_name.h"

namespace cohort::dds {
namespace {

constexpr dds_duration_t kMaxBlocking = DDS_SECS(5);  // a write waits this long for a full reader

/// Reliable keep-all: nothing a lockstep consumer needs is dropped or overwritten.
dds_qos_t* data_qos(End end, double lease_s, std::uint64_t hash) {
  dds_qos_t* q = new_qos(DdsQos{true, false, 1}, end, lease_s, hash);
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, kMaxBlocking);
  return q;
}

/// Reliable, transient-local, keep-last 1: the latest status reaches a peer that matches late.
dds_qos_t* status_qos(End end, double lease_s) {
  return new_qos(DdsQos{true, true, 1}, end, lease_s, idl_hash(*msg_type<LockstepStatus>()));
}

std::string status_topic_name(const std::string& process) {
  return "cohort/lockstep/" + process;
}

void add_unique(std::vector<std::string>& list, const std::string& s) {
  for (const std::string& x : list)
    if (x == s) return;
  list.push_back(s);
}

// Listener callbacks, on Cyclone's threads.
void on_data(dds_entity_t reader, void* arg) {
  auto* im = static_cast<LockstepLink::Impl::Import*>(arg);
  constexpr int kBatch = 16;
  ddsi_serdata* data[kBatch];
  dds_sample_info_t info[kBatch];
  for (;;) {
    const dds_return_t n = dds_takecdr(reader, data, kBatch, info, DDS_ANY_STATE);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      if (info[i].valid_data) im->link->got_sample(*im, data[i], info[i]);
      ddsi_serdata_unref(data[i]);
    }
    if (n < kBatch) break;
  }
}

void on_status(dds_entity_t reader, void* arg) {
  auto* peer = static_cast<LockstepLink::Impl::Peer*>(arg);
  const MsgType& type = *msg_type<LockstepStatus>();
  ddsi_serdata* data[4];
  dds_sample_info_t info[4];
  for (;;) {
    const dds_return_t n = dds_takecdr(reader, data, 4, info, DDS_ANY_STATE);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      LockstepStatus s;
      const SerializedView bytes = serdata_bytes(data[i]);
      const bool good = info[i].valid_data && type.decode_cdr(bytes.data, bytes.size, &s);
      ddsi_serdata_unref(data[i]);
      if (good) peer->link->got_status(*peer, s);
    }
    if (n < 4) break;
  }
}

void on_liveliness(dds_entity_t, const dds_liveliness_changed_status_t status, void* arg) {
  auto* peer = static_cast<LockstepLink::Impl::Peer*>(arg);
  if (status.alive_count_change < 0 && status.alive_count == 0) peer->link->lost(*peer);
}

void on_matched(dds_entity_t, const dds_subscription_matched_status_t status, void* arg) {
  auto* peer = static_cast<LockstepLink::Impl::Peer*>(arg);
  if (status.current_count_change < 0 && status.current_count == 0) peer->link->lost(*peer);
}

dds_entity_t make_reader(dds_entity_t participant, dds_entity_t topic, dds_qos_t* qos,
                         dds_listener_t* listener, const std::string& name) {
  const dds_entity_t r = dds_create_reader(participant, topic, qos, listener);
  dds_delete_listener(listener);
  dds_delete_qos(qos);
  return checked(r, "cannot create a DDS reader on " + name);
}

dds_entity_t make_writer(dds_entity_t participant, dds_entity_t topic, dds_qos_t* qos,
                         const std::string& name) {
  const dds_entity_t w = dds_create_writer(participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  return checked(w, "cannot create a DDS writer on " + name);
}

}  // namespace

LockstepLink::Impl::Impl(DdsParticipant& p, LinkPlan pl, LinkHandlers h)
    : participant(p), plan(std::move(pl)), handlers(std::move(h)) {
  if (plan.exports.size() > kMaxLockstepExports)
    throw std::runtime_error("lockstep: process '" + plan.process + "' exports " +
                             std::to_string(plan.exports.size()) + " topics to other processes; at most " +
                             std::to_string(kMaxLockstepExports) + " are supported");
  for (const LinkTopic& t : plan.exports)
    for (const std::string& c : t.consumers) add_unique(peer_names, c);
  for (const LinkTopic& t : plan.imports) add_unique(peer_names, t.producer);
  for (const std::string& p : plan.peers) add_unique(peer_names, p);
  self = guid_of(participant.entity());
  own.run = plan.run;
  own.participant = self;
  watcher = std::thread([this] { watch(); });
}

LockstepLink::Impl::~Impl() {
  // Readers first: dds_delete waits for a listener call in progress, and none comes after.
  for (auto& im : imports) dds_delete(im->reader);
  for (auto& pe : peers) dds_delete(pe->reader);
  {
    std::lock_guard<std::mutex> lock(mutex);
    quit = true;
  }
  changed.notify_all();
  watcher.join();
  for (auto& ex : exports) dds_delete(ex->writer);
  if (status_writer > 0) dds_delete(status_writer);
  for (auto& im : imports) dds_delete(im->topic);
  for (auto& pe : peers) dds_delete(pe->topic);
  for (auto& ex : exports) dds_delete(ex->topic);
  if (status_topic > 0) dds_delete(status_topic);
}

void LockstepLink::Impl::create_exports() {
  const double lease = participant.options().lease_s;
  for (const LinkTopic& t : plan.exports) {
    auto ex = std::make_unique<Export>();
    ex->dds_topic = dds_topic_name(t.channel);
    ex->consumers = t.consumers;
    const ddsi_sertype* sertype = nullptr;
    ex->topic = create_topic(participant.entity(), ex->dds_topic, t.type->name, t.type, &sertype);
    exports.push_back(std::move(ex));
    Export& e = *exports.back();
    e.writer = make_writer(participant.entity(), e.topic, data_qos(End::Writer, lease, idl_hash(*t.type)),
                           e.dds_topic);
  }
}

void LockstepLink::Impl::create_imports() {
  const double lease = participant.options().lease_s;
  for (std::size_t i = 0; i < plan.imports.size(); ++i) {
    const LinkTopic& t = plan.imports[i];
    auto im = std::make_unique<Import>();
    im->link = this;
    im->index = i;
    im->dds_topic = dds_topic_name(t.channel);
    im->producer = t.producer;
    im->type = t.type;
    im->scratch = t.type->make_slot(t.type);
    const ddsi_sertype* sertype = nullptr;
    im->topic = create_topic(participant.entity(), im->dds_topic, t.type->name, t.type, &sertype);
    imports.push_back(std::move(im));
    Import& m = *imports.back();
    dds_listener_t* listener = dds_create_listener(&m);
    dds_lset_data_available(listener, on_data);
    m.reader = make_reader(participant.entity(), m.topic, data_qos(End::Reader, lease, idl_hash(*t.type)),
                           listener, m.dds_topic);
  }
}

void LockstepLink::Impl::create_status() {
  const MsgType* type = msg_type<LockstepStatus>();
  const double lease = participant.options().lease_s;
  const ddsi_sertype* sertype = nullptr;
  const std::string own_topic = status_topic_name(plan.process);
  status_topic = create_topic(participant.entity(), own_topic, type->name, type, &sertype);
  status_writer = make_writer(participant.entity(), status_topic, status_qos(End::Writer, lease), own_topic);
  for (const std::string& name : peer_names) {
    auto pe = std::make_unique<Peer>();
    pe->link = this;
    pe->name = name;
    pe->dds_topic = status_topic_name(name);
    pe->topic = create_topic(participant.entity(), pe->dds_topic, type->name, type, &sertype);
    peers.push_back(std::move(pe));
    Peer& peer = *peers.back();
    dds_listener_t* listener = dds_create_listener(&peer);
    dds_lset_data_available(listener, on_status);
    dds_lset_liveliness_changed(listener, on_liveliness);
    dds_lset_subscription_matched(listener, on_matched);
    peer.reader = make_reader(participant.entity(), peer.topic, status_qos(End::Reader, lease), listener,
                              peer.dds_topic);
  }
}

void LockstepLink::Impl::publish(RunState state) {
  own.state = state;
  checked(dds_write(status_writer, &own), "cannot publish the status of " + plan.process);
  ++reports;
}

void LockstepLink::Impl::got_sample(Import& im, const ddsi_serdata* data, const dds_sample_info_t& info) {
  if (info.publication_handle != im.writer.load(std::memory_order_acquire)) {
    im.foreign.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const SerializedView bytes = serdata_bytes(data);
  std::lock_guard<std::mutex> lock(im.mutex);
  if (!im.type->decode_cdr(bytes.data, bytes.size, im.scratch->data)) {
    fail("lockstep: a sample of " + im.dds_topic + " from process " + im.producer + " does not decode as " +
         im.type->name);
    return;
  }
  im.received.fetch_add(1, std::memory_order_relaxed);
  handlers.sample(im.index, info.source_timestamp, im.scratch->data);
}

// --- LockstepLink --------------------------------------------------------------------------

LockstepLink::LockstepLink(DdsParticipant& participant, LinkPlan plan, LinkHandlers handlers)
    : impl_(std::make_unique<Impl>(participant, std::move(plan), std::move(handlers))) {
  impl_->create_status();
  impl_->create_exports();
  impl_->create_imports();
}

LockstepLink::~LockstepLink() = default;

const std::vector<std::string>& LockstepLink::peers() const {
  return impl_->peer_names;
}

void LockstepLink::send(std::size_t i, const Slot& sample) {
  if (impl_->failed.load(std::memory_order_acquire)) throw std::runtime_error(impl_->failure());
  Impl::Export& ex = *impl_->exports.at(i);
  const dds_return_t rc = dds_write_ts(ex.writer, sample.data, sample.stamp_ns);
  if (rc < 0) {
    if (impl_->failed.load(std::memory_order_acquire)) throw std::runtime_error(impl_->failure());
    throw std::runtime_error("lockstep: cannot write " + ex.dds_topic + ": " + dds_strretcode(rc) +
                             " (does a reader of it no longer take samples?)");
  }
  ++ex.sent;
}

namespace {
void fill(Bounded<std::uint64_t, kMaxLockstepExports>& to, const std::vector<std::uint64_t>& from) {
  to.clear();
  for (std::uint64_t v : from) to.push_back(v);
}
}  // namespace

void LockstepLink::report(const std::vector<std::uint64_t>& steps,
                          const std::vector<std::uint64_t>& samples) {
  fill(impl_->own.steps, steps);
  fill(impl_->own.samples, samples);
  impl_->publish(RunState::Running);
}

bool LockstepLink::finish(RunState end, const std::vector<std::uint64_t>& steps,
                          const std::vector<std::uint64_t>& samples, std::chrono::milliseconds timeout) {
  fill(impl_->own.steps, steps);
  fill(impl_->own.samples, samples);
  impl_->own.reason.assign(end == RunState::Failed ? impl_->failure() : std::string());
  try {
    impl_->publish(end);
  } catch (const std::runtime_error&) {
    return false;
  }
  const dds_duration_t t = static_cast<dds_duration_t>(timeout.count()) * DDS_NSECS_IN_MSEC;
  bool acked = dds_wait_for_acks(impl_->status_writer, t) == DDS_RETCODE_OK;
  if (end == RunState::Finished)
    for (auto& ex : impl_->exports) acked = dds_wait_for_acks(ex->writer, t) == DDS_RETCODE_OK && acked;
  return acked;
}

LockstepLink::Stats LockstepLink::stats() const {
  Stats s;
  for (const auto& ex : impl_->exports) s.sent += ex->sent;
  for (const auto& im : impl_->imports) {
    s.received += im->received.load(std::memory_order_relaxed);
    s.foreign += im->foreign.load(std::memory_order_relaxed);
  }
  s.reports = impl_->reports;
  return s;
}

}  // namespace cohort::dds
