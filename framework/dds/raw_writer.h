// DdsRawWriter: writes prepared bytes on a DDS topic, as a foreign program could (tests of what
// a DdsReader refuses: truncated or random payloads, a struct of the same name with other fields).
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "framework/dds/participant.h"
#include "framework/dds/qos.h"

struct ddsi_sertype;

namespace cohort::dds {

class DdsRawWriter {
 public:
  /// A writer on DDS topic `dds_topic` with type name `type_name`, carrying `idl_hash` as
  /// cohort's user data (nullopt: none, as a program built by idlc). The participant must
  /// outlive it. Throws std::runtime_error when Cyclone refuses the topic or writer.
  DdsRawWriter(DdsParticipant& participant, const std::string& dds_topic, const std::string& type_name,
               std::optional<std::uint64_t> idl_hash, const DdsQos& qos = dds_qos(Delivery::State));
  ~DdsRawWriter();
  DdsRawWriter(const DdsRawWriter&) = delete;
  DdsRawWriter& operator=(const DdsRawWriter&) = delete;

  /// Writes `bytes` as the serialised sample (encapsulation header included, if any); false
  /// when Cyclone refuses.
  bool write(const std::vector<std::uint8_t>& bytes);
  /// Waits until at least n readers match, at most `timeout`; true if they do.
  bool wait_matched(std::uint32_t n, std::chrono::milliseconds timeout);

 private:
  std::int32_t topic_ = 0;
  std::int32_t writer_ = 0;
  const ::ddsi_sertype* sertype_ = nullptr;
};

}  // namespace cohort::dds
