// DdsWriter: a sink that publishes the samples of the topics it is subscribed to on DDS.
//
// Each subscribed topic "component.port" gets a DDS topic (dds_topic_name) typed by its
// message's IDL name, and a writer that offers an AUTOMATIC liveliness lease of the
// participant's DdsOptions::lease_s and carries the hash of the message's IDL as user data, so a
// reader with a different struct of the same name notices, with the participant's
// DdsOptions::process, so a reader can say which process went silent. on_sample encodes the
// sample straight into Cyclone's serdata and writes it (about 2 us), with the sample's stamp (the
// run's clock, Slot::stamp_ns) as its DDS source timestamp, so a recorder on the network logs it
// at the time `cohort run --record` would. It runs on the loop thread and does not block on
// best-effort topics; on reliable ones Cyclone may block for up to 100 ms when a reader's buffer
// is full.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/io.h"
#include "framework/dds/participant.h"
#include "framework/dds/qos.h"

namespace cohort::dds {

class DdsWriter final : public Sink {
 public:
  /// QoS of a topic; unset: dds_qos of its message type's delivery (MsgType::delivery). A run
  /// of a graph passes dds_qos(spec.delivery_of(topic.name, *topic.type)).
  using QosFor = std::function<DdsQos(const Topic& topic)>;

  /// The participant must outlive the writer.
  explicit DdsWriter(DdsParticipant& participant, QosFor qos_for = {});
  ~DdsWriter() override;
  DdsWriter(const DdsWriter&) = delete;
  DdsWriter& operator=(const DdsWriter&) = delete;

  /// Creates the DDS topic and writer; throws std::runtime_error when Cyclone refuses them.
  void on_subscribe(const Topic& topic) override;
  void on_sample(const Topic& topic, const Slot& sample) override;

  struct Stats {
    std::string channel;        ///< "component.port"
    std::string dds_topic;      ///< "cohort/component/port"
    std::uint64_t written = 0;  ///< samples handed to Cyclone
    std::uint64_t failed = 0;   ///< writes Cyclone refused (counted, not thrown)
    std::uint32_t matched = 0;  ///< readers matched now
  };
  std::vector<Stats> stats() const;

 private:
  struct Channel;
  DdsParticipant& participant_;
  QosFor qos_for_;
  std::vector<std::unique_ptr<Channel>> channels_;
  std::vector<Channel*> by_topic_;  // Topic::index -> its channel
};

}  // namespace cohort::dds
