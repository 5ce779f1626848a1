#include "framework/dds/matched.h"

#include <cstring>

#include "framework/dds/idl.h"

namespace cohort::dds {
namespace {

Guid bytes_of(const dds_guid_t& g) {
  Guid out;
  std::memcpy(out.data(), g.v, out.size());
  return out;
}

MatchedEndpoint describe(dds_instance_handle_t handle, dds_builtintopic_endpoint_t* ep) {
  MatchedEndpoint m;
  m.handle = handle;
  if (!ep) return m;
  m.participant = bytes_of(ep->participant_key);
  void* ud = nullptr;
  std::size_t size = 0;
  if (ep->qos && dds_qget_userdata(ep->qos, &ud, &size)) m.idl_hash = parse_idl_user_data(ud, size);
  dds_free(ud);
  dds_builtintopic_free_endpoint(ep);
  return m;
}

/// The instance handles `list` reports (dds_get_matched_subscriptions or _publications).
template <class List>
std::vector<dds_instance_handle_t> handles(dds_entity_t e, List list) {
  std::vector<dds_instance_handle_t> h(16);
  for (;;) {
    const dds_return_t n = list(e, h.data(), h.size());
    if (n < 0) return {};
    if (static_cast<std::size_t>(n) <= h.size()) {
      h.resize(static_cast<std::size_t>(n));
      return h;
    }
    h.resize(static_cast<std::size_t>(n));
  }
}

}  // namespace

std::vector<MatchedEndpoint> matched_readers(dds_entity_t writer) {
  std::vector<MatchedEndpoint> out;
  for (dds_instance_handle_t h : handles(writer, dds_get_matched_subscriptions))
    out.push_back(describe(h, dds_get_matched_subscription_data(writer, h)));
  return out;
}

std::vector<MatchedEndpoint> matched_writers(dds_entity_t reader) {
  std::vector<MatchedEndpoint> out;
  for (dds_instance_handle_t h : handles(reader, dds_get_matched_publications))
    out.push_back(describe(h, dds_get_matched_publication_data(reader, h)));
  return out;
}

Guid guid_of(dds_entity_t entity) {
  dds_guid_t g;
  if (dds_get_guid(entity, &g) != DDS_RETCODE_OK) return Guid{};
  return bytes_of(g);
}

}  // namespace cohort::dds
