#include "framework/dds/entities.h"

#include <stdexcept>

#include "framework/dds/idl.h"
#include "framework/dds/sertype.h"

namespace cohort::dds {

dds_entity_t checked(dds_entity_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error(what + ": " + dds_strretcode(rc));
  return rc;
}

dds_entity_t create_topic(dds_entity_t p, const std::string& name, const std::string& type_name,
                          const MsgType* msg, const ddsi_sertype** sertype) {
  ddsi_sertype* st = new_sertype(type_name, msg, name);
  const dds_entity_t topic = dds_create_topic_sertype(p, name.c_str(), &st, nullptr, nullptr, nullptr);
  if (topic < 0) {
    ddsi_sertype_unref(st);
    checked(topic, "cannot create DDS topic " + name + " (" + type_name + ")");
  }
  *sertype = st;
  return topic;
}

dds_qos_t* new_qos(const DdsQos& q, End end, double lease_s, std::optional<std::uint64_t> idl_hash) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, q.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(100));
  dds_qset_durability(qos, q.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, q.depth);
  // What a transient-local writer keeps for late joiners is its durability service's history
  // (Cyclone's default: the last sample only), not its own history.
  if (q.transient_local)
    dds_qset_durability_service(qos, 0, DDS_HISTORY_KEEP_LAST, q.depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC,
                      end == End::Writer ? static_cast<dds_duration_t>(lease_s * 1e9) : DDS_INFINITY);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  if (idl_hash) {
    const std::string ud = idl_user_data(*idl_hash);
    dds_qset_userdata(qos, ud.data(), ud.size());
  }
  return qos;
}

std::optional<std::uint64_t> idl_hash_of(const dds_qos_t* qos) {
  void* ud = nullptr;
  std::size_t size = 0;
  std::optional<std::uint64_t> hash;
  if (qos && dds_qget_userdata(qos, &ud, &size)) hash = parse_idl_user_data(ud, size);
  dds_free(ud);
  return hash;
}

}  // namespace cohort::dds
