#include "framework/dds/discovery.h"

#include <dds/dds.h>

#include "framework/dds/entities.h"

namespace cohort::dds {
namespace {

DdsQos offered(const dds_qos_t* qos) {
  DdsQos q;
  dds_reliability_kind_t reliability;
  dds_duration_t blocking;
  if (qos && dds_qget_reliability(qos, &reliability, &blocking))
    q.reliable = reliability == DDS_RELIABILITY_RELIABLE;
  dds_durability_kind_t durability;
  if (qos && dds_qget_durability(qos, &durability)) q.transient_local = durability != DDS_DURABILITY_VOLATILE;
  dds_history_kind_t history;
  std::int32_t depth = 1;
  if (qos && dds_qget_history(qos, &history, &depth) && history == DDS_HISTORY_KEEP_LAST && depth > 0)
    q.depth = depth;
  return q;
}

}  // namespace

TopicDiscovery::TopicDiscovery(DdsParticipant& participant) {
  reader_ =
      checked(dds_create_reader(participant.entity(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
              "cannot read DDS discovery (DCPSPublication)");
}

TopicDiscovery::~TopicDiscovery() {
  dds_delete(reader_);
}

std::vector<DiscoveredWriter> TopicDiscovery::take() {
  std::vector<DiscoveredWriter> found;
  constexpr int kBatch = 16;
  for (;;) {
    void* samples[kBatch] = {};
    dds_sample_info_t info[kBatch];
    const dds_return_t n = dds_take(reader_, samples, info, kBatch, kBatch);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!info[i].valid_data || info[i].instance_state != DDS_IST_ALIVE) continue;
      const auto* ep = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      found.push_back({ep->topic_name ? ep->topic_name : "", ep->type_name ? ep->type_name : "",
                       offered(ep->qos), idl_hash_of(ep->qos)});
    }
    dds_return_loan(reader_, samples, n);
    if (n < kBatch) break;
  }
  return found;
}

}  // namespace cohort::dds
