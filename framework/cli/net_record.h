// `cohort record OUT.mcap`: a recorder on the network, in its own process. It finds the cohort
// topics on a DDS domain from Cyclone's discovery (DCPSPublication), reads each whose type a
// registered component reads or writes, and writes what `cohort run --record` writes: channels
// `component.port` with the message types' omgidl schemas, every sample re-encoded by cohort at
// its DDS source timestamp (the producer's run clock), lz4 chunks, indexes and summary, and the
// "cohort.run" metadata of the run that cohort processes announce (framework/dds/run_announcement.h).
//
//   NetworkRecording rec(args, registry);   // throws std::runtime_error (file, domain)
//   while (!stop) rec.poll(std::chrono::milliseconds(50));
//   rec.finish(stderr);
#pragma once

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/registry.h"
#include "framework/record/recorder.h"
#include "framework/record/run_recording.h"

namespace cohort {

namespace dds {
class DdsParticipant;
class DdsTap;
class RunListener;
class TopicDiscovery;
class Wakeup;
struct DiscoveredWriter;
struct RunAnnouncement;
}  // namespace dds

struct NetRecordArgs {
  std::string out;      ///< the MCAP file
  std::string topics;   ///< --topics: comma-separated globs of channels; empty: all
  unsigned domain = 0;  ///< --domain
  std::string network;  ///< --network IFACE; empty: loopback (or CYCLONEDDS_URI)
  double duration = 0;  ///< --duration [s of wall time]; 0: until SIGINT/SIGTERM
  bool quiet = false;
};

class NetworkRecording {
 public:
  /// Creates the file and joins the domain. Throws std::runtime_error (record::RecordError for
  /// the file) when either fails.
  NetworkRecording(const NetRecordArgs& args, const Registry& registry);
  ~NetworkRecording();
  NetworkRecording(const NetworkRecording&) = delete;
  NetworkRecording& operator=(const NetworkRecording&) = delete;

  /// Waits at most `wait` for samples, writes what arrived, and (at most every 50 ms) starts
  /// reading newly discovered topics and takes run announcements.
  void poll(std::chrono::milliseconds wait);
  /// Writes what is still queued, finishes the file and prints the summary to `err`: what was
  /// recorded (unless quiet) and, always, each channel's drops as a warning. False when writing
  /// failed (the error is printed).
  bool finish(std::FILE* err);

 private:
  struct Channel;
  void discover();
  void add_topic(const dds::DiscoveredWriter& w);
  void take_announcements();
  void note_announcement(const dds::RunAnnouncement& a);
  void drain();
  void warn(const std::string& message) const;

  NetRecordArgs args_;
  std::map<std::string, const MsgType*> types_;  // IDL name -> type, from the registry
  record::TopicFilter filter_;
  std::unique_ptr<record::Recorder> recorder_;
  std::unique_ptr<dds::Wakeup> wakeup_;
  std::unique_ptr<dds::DdsParticipant> participant_;
  std::unique_ptr<dds::TopicDiscovery> discovery_;
  std::unique_ptr<dds::RunListener> announcements_;
  std::vector<std::unique_ptr<Channel>> channels_;
  std::map<std::string, Channel*> by_dds_topic_;  // every topic seen; null: not recorded
  std::unique_ptr<dds::RunAnnouncement> run_;     // the announcement in the metadata
  std::chrono::steady_clock::time_point next_discovery_{};
  bool finished_ = false;
};

}  // namespace cohort
