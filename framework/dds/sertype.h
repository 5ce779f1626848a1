// Cyclone's sertype and serdata over cohort's CDR encoder (internal to framework/dds).
//
// A sample's serialised form is the XCDR1 little-endian encoding cohort derives from the
// message's field list (framework/core/serialize.h), with its encapsulation header: the same
// bytes a writer compiled by idlc from cohort's IDL produces, so endpoints of both kinds match
// on the type name and read each other. Writing encodes straight into the serdata; receiving
// copies the bytes once and leaves decoding to the reader's loop thread (DdsReader), so nothing
// is decoded on Cyclone's threads.
//
// Debian builds Cyclone with DDS_HAS_SHM, which adds members to these structs and their ops
// tables: the ops are zero-initialised and assigned by name.
#pragma once

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/core/msg_type.h"

namespace cohort::dds {

/// A new sertype named type_name for the DDS topic `topic`: one per topic, so that what its
/// receive path refuses is counted per topic. `msg` encodes written samples; null for a sertype
/// that only writes prepared bytes (serdata_from_bytes). Cyclone owns it once a topic uses it.
ddsi_sertype* new_sertype(const std::string& type_name, const MsgType* msg, const std::string& topic);

/// A serdata holding `bytes` as they are (encapsulation header included), for dds_writecdr.
ddsi_serdata* serdata_from_bytes(const ddsi_sertype* type, const std::uint8_t* bytes, std::size_t size);

/// The serialised bytes of a serdata of a cohort sertype (header included).
struct SerializedView {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};
SerializedView serdata_bytes(const ddsi_serdata* d);

/// Received samples the sertype refused before they reached a reader: shorter than the
/// encapsulation header, or with a header other than XCDR1 little endian (CDR_LE).
std::uint64_t refused_samples(const ddsi_sertype* type);

/// True for an encapsulation header cohort decodes: CDR_LE (0x00 0x01), any options.
bool accepted_header(const std::uint8_t* bytes, std::size_t size);

}  // namespace cohort::dds
