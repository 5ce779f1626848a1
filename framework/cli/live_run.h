// `--live [ADDR:]PORT` for the commands that run a graph: the live server (framework/live)
// wired to the executor, its RunOptions and the run's stop flag.
//
//   LiveArgs live;  add_live_options(cmd, live);                  // when the command is declared
//   std::unique_ptr<LiveRun> l;                                   // after the sinks, before ex.run(ro)
//   if (live.on() && !(l = start_live(live, ex, ro, quiet, code))) return code;
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "framework/exec/executor.h"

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

/// The live server of one run: stops it (closing every connection) when destroyed.
class LiveRun {
 public:
  struct Parts;
  explicit LiveRun(std::unique_ptr<Parts> parts);
  ~LiveRun();
  LiveRun(const LiveRun&) = delete;
  LiveRun& operator=(const LiveRun&) = delete;

 private:
  std::unique_ptr<Parts> parts_;
};

/// Subscribes the live feed to every topic of `ex`, starts the server, sets options.gate (and
/// options.rate to 1 on a simulated run unless --rate or --realtime was given) and prints the
/// URL to stderr (unless `quiet`). On failure prints "cohort: error: ..." and returns null with
/// `exit_code` set (2: a bad address, 1: it cannot be bound). Destroy the result after the run.
std::unique_ptr<LiveRun> start_live(const LiveArgs& args, Executor& ex, RunOptions& options, bool quiet,
                                    int& exit_code);

}  // namespace cohort
