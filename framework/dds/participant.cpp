#include "framework/dds/participant.h"

#include <dds/dds.h>

#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>

namespace cohort::dds {
namespace {

/// The domains this process created, shared by its participants.
struct Domains {
  struct Entry {
    dds_entity_t domain = 0;  // 0: configured by Cyclone itself (CYCLONEDDS_URI)
    int users = 0;
  };
  std::mutex mutex;
  std::map<std::uint32_t, Entry> entries;
};

Domains& domains() {
  static Domains d;
  return d;
}

/// `xml` (one of the configurations below) with the writers' linger duration of `o`.
std::string with_linger(std::string xml, const DdsOptions& o) {
  if (o.writer_linger_s < 0) return xml;
  const std::size_t end = xml.rfind("</Domain>");
  xml.insert(end, "<Internal><WriterLingerDuration>" + std::to_string(o.writer_linger_s) +
                      " s</WriterLingerDuration></Internal>");
  return xml;
}

std::string config_for(const DdsOptions& o) {
  if (!o.network.empty()) return with_linger(network_config(o.network), o);
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (uri && *uri) return std::string();
  return with_linger(loopback_config(), o);
}

}  // namespace

std::string loopback_config() {
  return "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain id=\"any\">"
         "<General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast></General>"
         "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
         "<MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>"
         "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
         "</Domain></CycloneDDS>";
}

std::string network_config(const std::string& interface_name) {
  return "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain id=\"any\">"
         "<General><Interfaces><NetworkInterface name=\"" +
         interface_name +
         "\"/></Interfaces></General>"
         "</Domain></CycloneDDS>";
}

DdsParticipant::DdsParticipant(const DdsOptions& options) : options_(options) {
  if (options.domain > 232)
    throw std::runtime_error("DDS domain " + std::to_string(options.domain) + " is out of range (0-232)");
  if (!(options.lease_s > 0)) throw std::runtime_error("the liveliness lease must be positive");
  Domains& d = domains();
  std::lock_guard<std::mutex> lock(d.mutex);
  Domains::Entry& e = d.entries[options.domain];
  if (e.users == 0) {
    const std::string config = config_for(options);
    if (!config.empty()) {
      const dds_entity_t dom = dds_create_domain(options.domain, config.c_str());
      if (dom < 0)
        throw std::runtime_error(
            "cannot create DDS domain " + std::to_string(options.domain) + ": " + dds_strretcode(dom) +
            (options.network.empty() ? "" : " (network interface '" + options.network + "')"));
      e.domain = dom;
    }
  }
  participant_ = dds_create_participant(options.domain, nullptr, nullptr);
  if (participant_ < 0) {
    const dds_return_t rc = participant_;
    if (e.users == 0 && e.domain > 0) dds_delete(e.domain);
    if (e.users == 0) d.entries.erase(options.domain);
    throw std::runtime_error("cannot create a DDS participant in domain " + std::to_string(options.domain) +
                             ": " + dds_strretcode(rc));
  }
  ++e.users;
}

DdsParticipant::~DdsParticipant() {
  Domains& d = domains();
  std::lock_guard<std::mutex> lock(d.mutex);
  dds_delete(participant_);
  auto it = d.entries.find(options_.domain);
  if (it == d.entries.end()) return;
  if (--it->second.users > 0) return;
  if (it->second.domain > 0) dds_delete(it->second.domain);
  d.entries.erase(it);
}

}  // namespace cohort::dds
