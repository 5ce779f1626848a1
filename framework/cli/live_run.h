// `--live [ADDR:]PORT` for the commands that run a graph or replay a recording: the live session
// (framework/live) wired to the run loop, its RunOptions and the run's stop flag.
//
//   LiveArgs live;  add_live_options(cmd, live);                  // when the command is declared
//   std::unique_ptr<live::LiveSession> l;                         // after the sinks, before ex.run(ro)
//   if (live.on() && !(l = start_live(live, ex, reg, ro, {}, quiet, code))) return code;
//   ... run ...;  if (l) l->finish();
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "framework/core/registry.h"
#include "framework/core/run_gate.h"
#include "framework/exec/executor.h"
#include "framework/live/live_session.h"
#include "framework/record/mcap_reader.h"

namespace cohort {

struct LiveArgs {
  std::string where;  ///< "[ADDR:]PORT" as given; empty: no --live
  std::string root;   ///< --live-root: directory whose files HTTP GET serves
  const CLI::App* command = nullptr;
  bool on() const { return command != nullptr && command->count("--live") > 0; }
};

/// Declares --live and --live-root on `cmd`.
void add_live_options(CLI::App* cmd, LiveArgs& args);

/// Splits "[ADDR:]PORT" ("8765", "0.0.0.0:8765", "[::1]:8765"; "" is 127.0.0.1:8765); false when
/// it is not of that form or the port is not in 0..65535 (0: any free port).
bool parse_live_address(const std::string& where, std::string& address, int& port);

/// The page bundle served when --live-root is not given: `<exe dir>/web`, else
/// `<exe dir>/../share/cohort/web` (an installed binary), whichever holds index.html; "" when
/// neither does.
std::string default_live_root();

/// What a graph's live session has besides the graph.
struct LiveGraphExtras {
  /// A replay: seeks within [first, second] [ns]; a seek backwards refused with no_seek_back
  /// unless that is empty.
  std::optional<std::pair<std::int64_t, std::int64_t>> seek_range;
  std::string no_seek_back;
  std::vector<std::string> unfed;  ///< external channels nothing feeds: not served
  std::vector<live::LiveSession::Drops> drops;
  std::vector<std::pair<std::string, std::string>> metadata;  ///< serverInfo metadata
};

/// cohort run and cohort replay --graph: serves every topic and external channel of `ex` and the
/// live graph, sets options.gate (and options.rate to 1 on a simulated run unless --rate or
/// --realtime was given) and prints the URLs to stderr (unless `quiet`). On failure prints
/// "cohort: error: ..." and returns null with `exit_code` set (2: a bad address, 1: it cannot be
/// bound). The executor must outlive the session; call finish() after the run.
std::unique_ptr<live::LiveSession> start_live(const LiveArgs& args, Executor& ex, const Registry& reg,
                                              RunOptions& options, LiveGraphExtras extras, bool quiet,
                                              int& exit_code);

/// What a dry replay's live session serves: the recording's channels (by channel id) and, when
/// the recording holds the graph of a cohort run that loads, that graph.
struct LiveRecording {
  record::McapReader* reader = nullptr;
  std::string file;
  std::vector<std::uint16_t> channels;          ///< channel ids played
  std::uint64_t origin_ns = 0;                  ///< log time of time 0
  std::pair<std::int64_t, std::int64_t> range;  ///< what may be sought [ns]
  double rate = 1;
  const std::atomic<bool>* stop = nullptr;
};

/// cohort replay FILE --live: the session, its channel index for each played channel id
/// (`channel_index`, by id), started. Failure as start_live().
std::unique_ptr<live::LiveSession> start_live_replay(const LiveArgs& args, const LiveRecording& rec,
                                                     const Registry& reg, std::vector<int>& channel_index,
                                                     bool quiet, int& exit_code);

}  // namespace cohort
