// The remote endpoints matched with a writer or reader, told apart by their participant
// (internal to framework/dds).
#pragma once

#include <dds/dds.h>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace cohort::dds {

/// A DDS GUID (of a participant) as bytes.
using Guid = std::array<std::uint8_t, 16>;

struct MatchedEndpoint {
  dds_instance_handle_t handle = 0;       ///< the remote endpoint's instance handle here
  Guid participant{};                     ///< GUID of its participant
  std::optional<std::uint64_t> idl_hash;  ///< the IDL hash in its user data (cohort endpoints)
};

/// The readers matched with `writer` now.
std::vector<MatchedEndpoint> matched_readers(dds_entity_t writer);
/// The writers matched with `reader` now.
std::vector<MatchedEndpoint> matched_writers(dds_entity_t reader);
/// The GUID of an entity (a participant's is what its endpoints name as theirs).
Guid guid_of(dds_entity_t entity);

}  // namespace cohort::dds
