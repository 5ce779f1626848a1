#include "framework/cli/live_run.h"

#include <cstdio>

#include "framework/cli/commands.h"
#include "framework/live/live_server.h"

namespace cohort {

struct LiveRun::Parts {
  live::LiveFeed feed;
  std::unique_ptr<live::RunControl> control;
  std::unique_ptr<live::LiveServer> server;
};

LiveRun::LiveRun(std::unique_ptr<Parts> parts) : parts_(std::move(parts)) {}

LiveRun::~LiveRun() {
  if (parts_ && parts_->server) parts_->server->stop();
}

void add_live_options(CLI::App* cmd, LiveArgs& args) {
  args.command = cmd;
  cmd->add_option("--live", args.where,
                  "serve the run live (foxglove.websocket.v1) on [ADDR:]PORT (default 127.0.0.1:8765); a "
                  "simulated run is then paced at --rate 1 unless --rate says otherwise")
      ->expected(0, 1);
  cmd->add_option("--live-root", args.root,
                  "with --live: directory whose files HTTP GET serves (default none)");
}

bool parse_live_address(const std::string& where, std::string& address, int& port) {
  address = "127.0.0.1";
  port = 8765;
  if (where.empty()) return true;
  std::string port_text = where;
  if (where[0] == '[') {  // [IPv6]:PORT
    const auto close = where.find("]:");
    if (close == std::string::npos) return false;
    address = where.substr(1, close - 1);
    port_text = where.substr(close + 2);
  } else if (const auto colon = where.rfind(':'); colon != std::string::npos) {
    address = where.substr(0, colon);
    port_text = where.substr(colon + 1);
    if (address.find(':') != std::string::npos) return false;  // an IPv6 address needs brackets
  }
  if (address.empty() || port_text.empty() || port_text.size() > 5 ||
      port_text.find_first_not_of("0123456789") != std::string::npos)
    return false;
  port = std::stoi(port_text);
  return port <= 65535;
}

std::unique_ptr<LiveRun> start_live(const LiveArgs& args, Executor& ex, RunOptions& options, bool quiet,
                                    int& exit_code) {
  live::LiveOptions lo;
  int port = 0;
  if (!parse_live_address(args.where, lo.address, port)) {
    std::fprintf(stderr, "cohort: error: --live %s: expected [ADDR:]PORT, e.g. 8765 or 127.0.0.1:8765\n",
                 args.where.c_str());
    exit_code = kBadInput;
    return nullptr;
  }
  lo.port = static_cast<std::uint16_t>(port);
  lo.static_dir = args.root;
  lo.metadata = {{"graph", ex.spec().file}};
  const bool wall = ex.spec().clock.mode == ClockMode::Wall;
  if (!wall && args.command->count("--rate") == 0 && args.command->count("--realtime") == 0)
    options.rate = 1.0;

  auto parts = std::make_unique<LiveRun::Parts>();
  ex.subscribe(parts->feed, [](const Topic&) { return true; });
  parts->control = std::make_unique<live::RunControl>(options.rate, wall, options.stop);
  parts->server = std::make_unique<live::LiveServer>(parts->feed, *parts->control,
                                                     live::topic_edges(ex.spec(), parts->feed.topics()), lo);
  try {
    parts->server->start();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cohort: error: %s\n", e.what());
    exit_code = kFailure;
    return nullptr;
  }
  live::RunControl* control = parts->control.get();
  options.gate = [control, &ex](double& rate) { return control->before_tick(ex.now_ns(), rate); };
  if (!quiet)
    std::fprintf(stderr,
                 "live: %s (foxglove.websocket.v1; in Foxglove: Open connection, Foxglove WebSocket)\n",
                 parts->server->url().c_str());
  return std::make_unique<LiveRun>(std::move(parts));
}

}  // namespace cohort
