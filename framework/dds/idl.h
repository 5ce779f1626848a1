// The IDL of cohort's message types for DDS: what `cohort idl` prints for idlc and other DDS
// tools, and the hash peers compare to tell two different structs of one name apart.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "framework/core/msg_type.h"

namespace cohort::dds {

/// IDL defining every given type and the structs they use, each struct once, dependencies
/// first, each marked @final (the extensibility cohort's XCDR1 encoding has; idlc 0.10 warns
/// that its default may change).
std::string dds_idl(const std::vector<const MsgType*>& types);

/// 64-bit FNV-1a hash of MsgType::idl(): equal for the same fields, names and order.
std::uint64_t idl_hash(const MsgType& type);

/// The user data a cohort endpoint carries: "cohort.idl=" and the hash as 16 hex digits, then,
/// when `process` is not empty, ";process=" and the name of the process that owns the endpoint
/// (a writer's, so that its readers can say whose liveliness changed).
std::string idl_user_data(std::uint64_t hash, const std::string& process = "");

/// The hash in user data written by idl_user_data; nullopt for other user data (a foreign
/// endpoint, which carries none).
std::optional<std::uint64_t> parse_idl_user_data(const void* data, std::size_t size);

/// A hash as the 16 hex digits users compare.
std::string idl_hash_hex(std::uint64_t hash);

/// The warning for a writer on `dds_topic` whose `type_name` has another IDL hash than ours:
/// its samples are dropped.
std::string idl_mismatch_warning(const std::string& dds_topic, const std::string& type_name,
                                 std::uint64_t theirs, std::uint64_t ours);

/// The process name in user data written by idl_user_data; "" when there is none.
std::string parse_process_user_data(const void* data, std::size_t size);

}  // namespace cohort::dds
