// `cohort run GRAPH --dds`: the graph's `external:` channels are read from DDS and every topic
// it produces is published on DDS (framework/dds), so graphs in separate processes feed each
// other. Kept out of cmd_run.cpp so that the run command stays one page.
#pragma once

#include <map>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "framework/core/registry.h"
#include "framework/exec/executor.h"
#include "framework/graph/loader.h"

namespace cohort {

namespace dds {
class DdsParticipant;
class DdsReader;
class DdsWriter;
class RunAnnouncer;
struct RunAnnouncement;
}  // namespace dds

struct DdsRunArgs {
  bool on = false;      ///< --dds
  unsigned domain = 0;  ///< --domain
  std::string network;  ///< --network IFACE; empty: loopback (or CYCLONEDDS_URI)
  const CLI::App* command = nullptr;
  /// --domain or --network was given (they need --dds or --process, which the command checks).
  bool placed() const {
    return command && (command->count("--domain") > 0 || command->count("--network") > 0);
  }
};

/// Adds --dds, --domain and --network to `cmd`.
void add_dds_run_options(CLI::App* cmd, DdsRunArgs& args);

/// The provider of a graph's external channels over DDS: every channel the graph lists, typed
/// by the inputs it feeds (a channel that feeds no input is left out, so the loader reports it).
ExternalChannels dds_external_channels(const std::string& graph, const Registry& registry);

/// What a process running `spec` (one process of it: `process`; "" for the whole graph)
/// announces on DDS: the "cohort.run" metadata `cohort run --record` writes (graph path and
/// text, seed, `overrides`) and the graph files read.
dds::RunAnnouncement run_announcement(const GraphSpec& spec,
                                      const std::map<std::string, std::string>& overrides,
                                      const std::string& process);

/// The DDS side of a run: one participant, a writer subscribed to every topic of `ex` and a
/// reader feeding every external channel, registered as its source.
class DdsBridge {
 public:
  /// `process`: the name this process's writers carry (its --process; "" with --dds). Each topic
  /// gets the QoS of its delivery in `whole` (GraphSpec::delivery_of), the graph `ex` runs a part
  /// of (or all of), so that the processes on both ends of a topic ask for the same; unless quiet,
  /// a note names each of ex's topics whose connections ask for different ones. Throws
  /// std::runtime_error when Cyclone refuses the domain, a topic or an endpoint.
  DdsBridge(const DdsRunArgs& args, const std::string& process, Executor& ex, const GraphSpec& whole,
            bool quiet);
  ~DdsBridge();
  /// Loop thread: adds the samples lost so far to by_topic (indexed as the topics of `ex`): writes
  /// Cyclone refused, and samples read that were dropped as bad (on external channels).
  void add_dropped(const Executor& ex, std::vector<std::uint64_t>& by_topic) const;
  /// Prints to stderr a warning for each channel that dropped samples, how often each writing
  /// process was seen gone and back (even when quiet) and, unless quiet, what each DDS topic
  /// carried.
  void report(bool quiet) const;
  /// Announces the run on the domain while the bridge lives (see run_announcement()), for
  /// recorders on the network. Throws std::runtime_error when Cyclone refuses.
  void announce(const dds::RunAnnouncement& announcement);

 private:
  std::unique_ptr<dds::DdsParticipant> participant_;
  std::unique_ptr<dds::DdsWriter> writer_;
  std::unique_ptr<dds::DdsReader> reader_;
  std::unique_ptr<dds::RunAnnouncer> announcer_;
};

}  // namespace cohort
