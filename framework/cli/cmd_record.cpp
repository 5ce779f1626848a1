// cohort record OUT.mcap: record the cohort topics of a DDS domain, as its own process on the
// network (framework/cli/net_record.h).
#include <chrono>
#include <cstdio>
#include <memory>

#include "framework/cli/commands.h"
#include "framework/cli/net_record.h"
#include "framework/cli/run_support.h"

namespace cohort {
namespace {

int record_network(const NetRecordArgs& a, const Registry& reg) {
  const StopOnSignal signals;
  std::unique_ptr<NetworkRecording> rec;
  try {
    rec = std::make_unique<NetworkRecording>(a, reg);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cohort record: error: %s\n", e.what());
    return kFailure;
  }
  if (!a.quiet)
    std::fprintf(stderr, "recording the cohort topics of DDS domain %u to %s%s\n", a.domain, a.out.c_str(),
                 a.duration > 0 ? "" : " (Ctrl-C ends it)");
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.duration);
  while (!signals.flag()->load() && (a.duration <= 0 || std::chrono::steady_clock::now() < until))
    rec->poll(std::chrono::milliseconds(50));
  return rec->finish(stderr) ? kOk : kFailure;
}

}  // namespace

void add_record_command(CLI::App& app, const Registry& reg, int& exit_code) {
  auto a = std::make_shared<NetRecordArgs>();
  CLI::App* cmd = app.add_subcommand(
      "record", "Record the cohort topics of a DDS domain to MCAP, as its own process on the network");
  cmd->add_option("out", a->out, "MCAP file to write")->required();
  cmd->add_option("--topics", a->topics,
                  "comma-separated globs of channels (component.port) to record (default all)");
  cmd->add_option("--domain", a->domain, "DDS domain id (default 0)")->check(CLI::Range(0, 232));
  cmd->add_option("--network", a->network, "use this network interface instead of loopback");
  cmd->add_option("--duration", a->duration, "stop after this many wall seconds (default: at SIGINT/SIGTERM)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet,-q", a->quiet, "print nothing but errors and warnings");
  cmd->callback([a, &reg, &exit_code] { exit_code = record_network(*a, reg); });
}

}  // namespace cohort
