#include "framework/dds/dds_tap.h"

#include <cstdio>
#include <deque>
#include <map>
#include <mutex>

#include "framework/dds/entities.h"
#include "framework/dds/idl.h"
#include "framework/dds/sertype.h"
#include "framework/dds/take_cdr.h"

namespace cohort::dds {
namespace {

/// Samples queued between two drains; beyond it the newest are dropped and counted.
constexpr std::size_t kQueueLimit = 16384;

struct Received {
  ddsi_serdata* data;
  dds_instance_handle_t publication;
  dds_time_t source_ns;
};

}  // namespace

struct DdsTap::Impl {
  // Caller's thread only.
  std::string dds_topic;
  const MsgType* type = nullptr;
  std::uint64_t hash = 0;
  Warn warn;
  Stats stats;
  std::unique_ptr<Slot> scratch;
  std::map<dds_instance_handle_t, bool> writers;  // publication -> its IDL agrees
  dds_entity_t topic = 0;
  dds_entity_t reader = 0;
  const ddsi_sertype* sertype = nullptr;
  // Shared with Cyclone's listener thread.
  Wakeup* wakeup = nullptr;
  std::mutex mutex;
  std::deque<Received> queue;
  std::uint64_t overflowed = 0;

  ~Impl() {
    for (Received& r : queue) ddsi_serdata_unref(r.data);
  }

  bool writer_agrees(dds_instance_handle_t publication) {
    const auto known = writers.find(publication);
    if (known != writers.end()) return known->second;
    dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader, publication);
    if (!ep) return true;  // already gone: its samples are judged by decoding alone
    const std::optional<std::uint64_t> theirs = idl_hash_of(ep->qos);
    dds_builtintopic_free_endpoint(ep);
    const bool agrees = !theirs || *theirs == hash;
    if (!agrees) warn(idl_mismatch_warning(dds_topic, type->name, *theirs, hash));
    writers.emplace(publication, agrees);
    return agrees;
  }
};

namespace {

// On Cyclone's thread: take and queue, nothing else.
void on_data_available(dds_entity_t reader, void* arg) {
  auto* t = static_cast<DdsTap::Impl*>(arg);
  // A full queue drops the new sample, counted: a recording keeps what it has, in order.
  const bool any = take_all_cdr(reader, t->mutex, [t](ddsi_serdata* data, const dds_sample_info_t& info) {
    if (t->queue.size() >= kQueueLimit) {
      ++t->overflowed;
      ddsi_serdata_unref(data);
      return false;
    }
    t->queue.push_back({data, info.publication_handle, info.source_timestamp});
    return true;
  });
  if (any) t->wakeup->notify();
}

}  // namespace

DdsTap::DdsTap(DdsParticipant& participant, const std::string& dds_topic, const MsgType& type,
               const DdsQos& q, Wakeup& wakeup, Warn warn)
    : impl_(std::make_unique<Impl>()) {
  Impl& t = *impl_;
  t.dds_topic = dds_topic;
  t.type = &type;
  t.hash = idl_hash(type);
  t.warn =
      warn ? std::move(warn) : [](const std::string& m) { std::fprintf(stderr, "warning: %s\n", m.c_str()); };
  t.scratch = type.make_slot(&type);
  t.wakeup = &wakeup;
  t.topic = create_topic(participant.entity(), dds_topic, type.name, &type, &t.sertype);
  dds_qos_t* qos = new_qos(q, End::Reader, participant.options().lease_s, t.hash);
  dds_listener_t* listener = dds_create_listener(&t);
  dds_lset_data_available(listener, on_data_available);
  t.reader = dds_create_reader(participant.entity(), t.topic, qos, listener);
  dds_delete_listener(listener);
  dds_delete_qos(qos);
  if (t.reader < 0) {
    const dds_return_t rc = t.reader;
    dds_delete(t.topic);
    checked(rc, "cannot create a DDS reader on " + dds_topic);
  }
}

DdsTap::~DdsTap() {
  dds_delete(impl_->reader);  // waits for a listener call in progress
  dds_delete(impl_->topic);
}

void DdsTap::drain(const OnSample& on_sample) {
  Impl& t = *impl_;
  std::deque<Received> got;
  {
    std::lock_guard<std::mutex> lock(t.mutex);
    got.swap(t.queue);
    t.stats.overflowed = t.overflowed;
  }
  for (const Received& r : got) {
    if (!t.writer_agrees(r.publication)) {
      ++t.stats.other_idl;
    } else {
      const SerializedView bytes = serdata_bytes(r.data);
      if (t.type->decode_cdr(bytes.data, bytes.size, t.scratch->data)) {
        ++t.stats.received;
        on_sample(t.scratch->data, r.source_ns);
      } else {
        ++t.stats.undecodable;
      }
    }
    ddsi_serdata_unref(r.data);
  }
}

DdsTap::Stats DdsTap::stats() const {
  Stats s = impl_->stats;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    s.overflowed = impl_->overflowed;
  }
  s.refused = refused_samples(impl_->sertype);
  dds_subscription_matched_status_t st;
  if (dds_get_subscription_matched_status(impl_->reader, &st) == DDS_RETCODE_OK)
    s.matched_writers = st.current_count;
  return s;
}

const std::string& DdsTap::dds_topic() const {
  return impl_->dds_topic;
}

}  // namespace cohort::dds
