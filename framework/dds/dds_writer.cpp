#include "framework/dds/dds_writer.h"

#include <dds/dds.h>

#include "framework/dds/entities.h"
#include "framework/dds/idl.h"
#include "framework/dds/topic_name.h"

namespace cohort::dds {

struct DdsWriter::Channel {
  Stats stats;
  dds_entity_t topic = 0;
  dds_entity_t writer = 0;
};

DdsWriter::DdsWriter(DdsParticipant& participant, QosFor qos_for)
    : participant_(participant), qos_for_(std::move(qos_for)) {}

DdsWriter::~DdsWriter() {
  for (auto& c : channels_) {
    dds_delete(c->writer);
    dds_delete(c->topic);
  }
}

void DdsWriter::on_subscribe(const Topic& topic) {
  auto c = std::make_unique<Channel>();
  c->stats.channel = topic.name;
  c->stats.dds_topic = dds_topic_name(topic.name);
  const ddsi_sertype* sertype = nullptr;
  c->topic = create_topic(participant_.entity(), c->stats.dds_topic, topic.type->name, topic.type, &sertype);
  const DdsQos q = qos_for_ ? qos_for_(topic) : dds_qos(topic.type->delivery);
  const std::uint64_t hash = idl_hash(*topic.type);
  dds_qos_t* qos = new_qos(q, End::Writer, participant_.options().lease_s, hash);
  const std::string ud = idl_user_data(hash, participant_.options().process);
  dds_qset_userdata(qos, ud.data(), ud.size());
  c->writer = dds_create_writer(participant_.entity(), c->topic, qos, nullptr);
  dds_delete_qos(qos);
  if (c->writer < 0) {
    const dds_return_t rc = c->writer;
    dds_delete(c->topic);
    checked(rc, "cannot create a DDS writer on " + c->stats.dds_topic);
  }
  if (by_topic_.size() <= static_cast<std::size_t>(topic.index)) by_topic_.resize(topic.index + 1u, nullptr);
  by_topic_[topic.index] = c.get();
  channels_.push_back(std::move(c));
}

void DdsWriter::on_sample(const Topic& topic, const Slot& sample) {
  Channel& c = *by_topic_[topic.index];
  if (dds_write_ts(c.writer, sample.data, sample.stamp_ns < 0 ? 0 : sample.stamp_ns) < 0) {
    ++c.stats.failed;
  } else {
    ++c.stats.written;
  }
}

std::vector<DdsWriter::Stats> DdsWriter::stats() const {
  std::vector<Stats> all;
  for (const auto& c : channels_) {
    Stats s = c->stats;
    dds_publication_matched_status_t st;
    if (dds_get_publication_matched_status(c->writer, &st) == DDS_RETCODE_OK) s.matched = st.current_count;
    all.push_back(std::move(s));
  }
  return all;
}

}  // namespace cohort::dds
