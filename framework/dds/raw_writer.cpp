#include "framework/dds/raw_writer.h"

#include <thread>

#include "framework/dds/entities.h"
#include "framework/dds/sertype.h"

namespace cohort::dds {

DdsRawWriter::DdsRawWriter(DdsParticipant& participant, const std::string& dds_topic,
                           const std::string& type_name, std::optional<std::uint64_t> idl_hash,
                           const DdsQos& q) {
  topic_ = create_topic(participant.entity(), dds_topic, type_name, nullptr, &sertype_);
  dds_qos_t* qos = new_qos(q, End::Writer, participant.options().lease_s, idl_hash);
  writer_ = dds_create_writer(participant.entity(), topic_, qos, nullptr);
  dds_delete_qos(qos);
  if (writer_ < 0) {
    const dds_return_t rc = writer_;
    dds_delete(topic_);
    checked(rc, "cannot create a DDS writer on " + dds_topic);
  }
}

DdsRawWriter::~DdsRawWriter() {
  dds_delete(writer_);
  dds_delete(topic_);
}

bool DdsRawWriter::write(const std::vector<std::uint8_t>& bytes) {
  return dds_writecdr(writer_, serdata_from_bytes(sertype_, bytes.data(), bytes.size())) >= 0;
}

bool DdsRawWriter::wait_matched(std::uint32_t n, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    dds_publication_matched_status_t st;
    if (dds_get_publication_matched_status(writer_, &st) == DDS_RETCODE_OK && st.current_count >= n)
      return true;
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace cohort::dds
