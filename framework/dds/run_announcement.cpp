#include "framework/dds/run_announcement.h"

#include <dds/dds.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <mutex>
#include <random>
#include <stdexcept>

#include "framework/dds/entities.h"
#include "framework/dds/idl.h"
#include "framework/dds/sertype.h"

namespace cohort::dds {
namespace {

const MsgType& part_type() {
  return *msg_type<RunAnnouncementPart>();
}

DdsQos announcement_qos() {
  return DdsQos{true, true, static_cast<std::int32_t>(kAnnouncementMaxParts)};
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void put_str(std::vector<std::uint8_t>& out, const std::string& s) {
  put_u32(out, static_cast<std::uint32_t>(s.size()));
  out.insert(out.end(), s.begin(), s.end());
}

/// Reads what put_u32 and put_str wrote; every read fails once one has.
struct ByteReader {
  const std::vector<std::uint8_t>& in;
  std::size_t at = 0;
  bool ok = true;
  std::uint32_t u32() {
    if (!ok || in.size() - at < 4) return ok = false, 0;
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(in[at++]) << (8 * i);
    return v;
  }
  std::string str() {
    const std::uint32_t n = u32();
    if (!ok || in.size() - at < n) return ok = false, std::string();
    std::string s(in.begin() + static_cast<std::ptrdiff_t>(at),
                  in.begin() + static_cast<std::ptrdiff_t>(at + n));
    at += n;
    return s;
  }
};

constexpr std::uint32_t kFormat = 1;  // first u32 of the encoding

std::uint64_t new_run_id() {
  std::random_device rd;
  const auto now = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
  return (static_cast<std::uint64_t>(rd()) << 32 ^ rd()) ^ now;
}

}  // namespace

std::vector<std::uint8_t> encode_announcement(const RunAnnouncement& a) {
  std::vector<std::uint8_t> out;
  put_u32(out, kFormat);
  put_str(out, a.process);
  put_u32(out, static_cast<std::uint32_t>(a.files.size()));
  for (const std::string& f : a.files) put_str(out, f);
  put_u32(out, static_cast<std::uint32_t>(a.entries.size()));
  for (const auto& [k, v] : a.entries) {
    put_str(out, k);
    put_str(out, v);
  }
  return out;
}

std::optional<RunAnnouncement> decode_announcement(const std::vector<std::uint8_t>& bytes) {
  ByteReader r{bytes};
  if (r.u32() != kFormat) return std::nullopt;
  RunAnnouncement a;
  a.process = r.str();
  const std::uint32_t files = r.u32();
  for (std::uint32_t i = 0; r.ok && i < files; ++i) a.files.push_back(r.str());
  const std::uint32_t entries = r.u32();
  for (std::uint32_t i = 0; r.ok && i < entries; ++i) {
    std::string k = r.str();
    a.entries[k] = r.str();
  }
  if (!r.ok || r.at != bytes.size()) return std::nullopt;
  return a;
}

// --- announcer --------------------------------------------------------------------------------

RunAnnouncer::RunAnnouncer(DdsParticipant& participant, const RunAnnouncement& announcement) {
  const std::vector<std::uint8_t> bytes = encode_announcement(announcement);
  const std::size_t parts = (bytes.size() + kAnnouncementPartBytes - 1) / kAnnouncementPartBytes;
  if (parts > kAnnouncementMaxParts)
    throw std::runtime_error("the run announcement (" + std::to_string(bytes.size()) + " bytes) is over " +
                             std::to_string(kAnnouncementMaxParts * kAnnouncementPartBytes) + " bytes");
  const ddsi_sertype* sertype = nullptr;
  topic_ = create_topic(participant.entity(), kRunTopic, part_type().name, &part_type(), &sertype);
  dds_qos_t* qos =
      new_qos(announcement_qos(), End::Writer, participant.options().lease_s, idl_hash(part_type()));
  writer_ = dds_create_writer(participant.entity(), topic_, qos, nullptr);
  dds_delete_qos(qos);
  if (writer_ < 0) {
    const dds_return_t rc = writer_;
    dds_delete(topic_);
    checked(rc, std::string("cannot create a DDS writer on ") + kRunTopic);
  }
  auto part = std::make_unique<RunAnnouncementPart>();
  part->run = new_run_id();
  part->count = static_cast<std::uint32_t>(parts);
  for (std::uint32_t i = 0; i < part->count; ++i) {
    part->index = i;
    part->bytes.clear();
    const std::size_t end = std::min(bytes.size(), (i + 1) * kAnnouncementPartBytes);
    for (std::size_t b = i * kAnnouncementPartBytes; b < end; ++b) part->bytes.push_back(bytes[b]);
    checked(dds_write(writer_, part.get()), std::string("cannot write on ") + kRunTopic);
  }
}

RunAnnouncer::~RunAnnouncer() {
  dds_delete(writer_);
  dds_delete(topic_);
}

// --- listener ---------------------------------------------------------------------------------

struct RunListener::Shared {
  std::mutex mutex;
  std::deque<std::vector<std::uint8_t>> received;  // serialised parts, header included
};

namespace {

// On Cyclone's thread: copy the bytes out, nothing else.
void on_part(dds_entity_t reader, void* arg) {
  auto* shared = static_cast<RunListener::Shared*>(arg);
  ddsi_serdata* data[1];
  dds_sample_info_t info[1];
  while (dds_takecdr(reader, data, 1, info, DDS_ANY_STATE) == 1) {
    if (info[0].valid_data) {
      const SerializedView v = serdata_bytes(data[0]);
      std::lock_guard<std::mutex> lock(shared->mutex);
      shared->received.emplace_back(v.data, v.data + v.size);
    }
    ddsi_serdata_unref(data[0]);
  }
}

}  // namespace

RunListener::RunListener(DdsParticipant& participant) : shared_(std::make_unique<Shared>()) {
  const ddsi_sertype* sertype = nullptr;
  topic_ = create_topic(participant.entity(), kRunTopic, part_type().name, &part_type(), &sertype);
  dds_qos_t* qos =
      new_qos(announcement_qos(), End::Reader, participant.options().lease_s, idl_hash(part_type()));
  dds_listener_t* listener = dds_create_listener(shared_.get());
  dds_lset_data_available(listener, on_part);
  reader_ = dds_create_reader(participant.entity(), topic_, qos, listener);
  dds_delete_listener(listener);
  dds_delete_qos(qos);
  if (reader_ < 0) {
    const dds_return_t rc = reader_;
    dds_delete(topic_);
    checked(rc, std::string("cannot create a DDS reader on ") + kRunTopic);
  }
}

RunListener::~RunListener() {
  dds_delete(reader_);  // waits for a listener call in progress
  dds_delete(topic_);
}

std::vector<RunAnnouncement> RunListener::take() {
  std::deque<std::vector<std::uint8_t>> got;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    got.swap(shared_->received);
  }
  std::vector<RunAnnouncement> done;
  auto part = std::make_unique<RunAnnouncementPart>();
  for (const auto& bytes : got) {
    if (!part_type().decode_cdr(bytes.data(), bytes.size(), part.get()) || part->count == 0 ||
        part->count > kAnnouncementMaxParts || part->index >= part->count) {
      ++bad_;
      continue;
    }
    auto& parts = pending_[part->run];
    if (parts.empty()) parts.resize(part->count);
    if (parts.size() != part->count) {
      ++bad_;
      continue;
    }
    parts[part->index] = std::vector<std::uint8_t>(part->bytes.begin(), part->bytes.end());
    bool complete = true;
    for (const auto& p : parts) complete = complete && p.has_value();
    if (!complete) continue;
    std::vector<std::uint8_t> whole;
    for (const auto& p : parts) whole.insert(whole.end(), p->begin(), p->end());
    pending_.erase(part->run);
    if (auto a = decode_announcement(whole)) {
      done.push_back(std::move(*a));
    } else {
      ++bad_;
    }
  }
  return done;
}

}  // namespace cohort::dds
