// Creating cohort's DDS topics, QoS, writers and readers (internal to framework/dds).
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <optional>
#include <string>

#include "framework/core/msg_type.h"
#include "framework/dds/qos.h"

struct ddsi_sertype;

namespace cohort::dds {

/// A topic of participant `p` named `name` whose type is called type_name and encoded by `msg`
/// (null: written only as prepared bytes). Sets *sertype to the sertype the topic uses. Throws
/// std::runtime_error with Cyclone's reason.
dds_entity_t create_topic(dds_entity_t p, const std::string& name, const std::string& type_name,
                          const MsgType* msg, const ddsi_sertype** sertype);

/// Which end a QoS is for: writers offer a liveliness lease, readers accept any.
enum class End { Writer, Reader };

/// The QoS of `q` for one end, XCDR1 only, carrying the IDL hash as user data when given
/// (dds_delete_qos it).
dds_qos_t* new_qos(const DdsQos& q, End end, double lease_s, std::optional<std::uint64_t> idl_hash);

/// The IDL hash a cohort endpoint's QoS carries as user data (new_qos); nullopt for a foreign
/// endpoint's QoS or a null one.
std::optional<std::uint64_t> idl_hash_of(const dds_qos_t* qos);

/// Throws std::runtime_error "what: Cyclone's reason" when rc is an error; returns rc.
dds_entity_t checked(dds_entity_t rc, const std::string& what);

}  // namespace cohort::dds
