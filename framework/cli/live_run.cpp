#include "framework/cli/live_run.h"

#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cstdio>

#include "framework/cli/commands.h"
#include "framework/cli/load.h"
#include "framework/live/executor_feed.h"

namespace cohort {
namespace {

bool given(const CLI::App* cmd, const char* name) {
  const CLI::Option* o = cmd->get_option_no_throw(name);
  return o != nullptr && o->count() > 0;
}

bool is_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string exe_dir() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  std::string p(buf, static_cast<std::size_t>(n));
  return p.substr(0, p.rfind('/'));
}

/// The server's options from --live and --live-root; false (after saying why) on a bad address.
bool server_options(const LiveArgs& args, live::LiveOptions& lo, int& exit_code) {
  int port = 0;
  if (!parse_live_address(args.where, lo.address, port)) {
    std::fprintf(stderr, "cohort: error: --live %s: expected [ADDR:]PORT, e.g. 8765 or 127.0.0.1:8765\n",
                 args.where.c_str());
    exit_code = kBadInput;
    return false;
  }
  lo.port = static_cast<std::uint16_t>(port);
  lo.static_dir = args.root.empty() ? default_live_root() : args.root;
  return true;
}

/// Starts the session and prints where to open it; false (after saying why) when it cannot bind.
bool start_and_print(live::LiveSession& s, const live::LiveOptions& lo, bool quiet, int& exit_code) {
  try {
    s.start();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cohort: error: %s\n", e.what());
    exit_code = kFailure;
    return false;
  }
  if (quiet) return true;
  const char* foxglove = "foxglove.websocket.v1; in Foxglove: Open connection, Foxglove WebSocket";
  if (!lo.static_dir.empty())
    std::fprintf(stderr, "live: open %s (the page, from %s); %s (%s)\n", s.page_url().c_str(),
                 lo.static_dir.c_str(), s.ws_url().c_str(), foxglove);
  else
    std::fprintf(
        stderr,
        "live: %s (%s); no page: no web bundle in %s/web or %s/../share/cohort/web (build web/, or give "
        "--live-root DIR)\n",
        s.ws_url().c_str(), foxglove, exe_dir().c_str(), exe_dir().c_str());
  return true;
}

/// A dry replay's components: the steps the recorded run had made by then (each steps from 0 on
/// its period); what they warned about is not recorded.
live::LiveSession::Progress recorded_progress(const live::GraphInfo& g) {
  std::vector<std::int64_t> periods;
  for (const auto& c : g.components) periods.push_back(c.period_ns);
  return [periods](std::int64_t now_ns, std::vector<live::ComponentProgress>& out) {
    out.resize(periods.size());
    for (std::size_t i = 0; i < periods.size(); ++i)
      out[i].steps = now_ns >= 0 ? static_cast<std::uint64_t>(now_ns / periods[i]) + 1 : 0;
  };
}

}  // namespace

void add_live_options(CLI::App* cmd, LiveArgs& args) {
  args.command = cmd;
  cmd->add_option("--live", args.where,
                  "serve the run live (the page over HTTP, foxglove.websocket.v1) on [ADDR:]PORT (default "
                  "127.0.0.1:8765); a simulated run is then paced at --rate 1 unless --rate says otherwise")
      ->expected(0, 1);
  cmd->add_option("--live-root", args.root,
                  "with --live: directory whose files HTTP GET serves (default: the page bundle next to the "
                  "executable, <exe dir>/web or <exe dir>/../share/cohort/web)");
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

std::string default_live_root() {
  const std::string dir = exe_dir();
  if (dir.empty()) return "";
  for (const std::string& root : {dir + "/web", dir + "/../share/cohort/web"})
    if (is_file(root + "/index.html")) return root;
  return "";
}

std::unique_ptr<live::LiveSession> start_live(const LiveArgs& args, Executor& ex, const Registry& reg,
                                              RunOptions& options, LiveGraphExtras extras, bool quiet,
                                              int& exit_code) {
  live::SessionOptions so;
  if (!server_options(args, so.server, exit_code)) return nullptr;
  so.server.metadata = {{"graph", ex.spec().file}};
  for (auto& m : extras.metadata) so.server.metadata.push_back(std::move(m));
  const bool wall = ex.spec().clock.mode == ClockMode::Wall;
  if (!wall && !given(args.command, "--rate") && !given(args.command, "--realtime")) options.rate = 1.0;
  so.rate = options.rate;
  so.rate_fixed = wall;
  so.stop = options.stop;
  so.step_ns = ex.step_ns();
  so.start_ns = ex.start_ns();
  so.seek_range = extras.seek_range;
  so.no_seek_back = extras.no_seek_back;

  auto s = std::make_unique<live::LiveSession>(so);
  live::serve_executor(*s, ex, reg, extras.unfed);
  for (auto& d : extras.drops) s->add_drops(std::move(d));
  if (!start_and_print(*s, so.server, quiet, exit_code)) return nullptr;
  options.gate = live::session_gate(*s, ex);
  return s;
}

std::unique_ptr<live::LiveSession> start_live_replay(const LiveArgs& args, const LiveRecording& rec,
                                                     const Registry& reg, std::vector<int>& channel_index,
                                                     bool quiet, int& exit_code) {
  live::SessionOptions so;
  if (!server_options(args, so.server, exit_code)) return nullptr;
  so.server.metadata = {{"recording", rec.file}};
  so.rate = rec.rate;
  so.stop = rec.stop;
  so.start_ns = rec.range.first;
  so.seek_range = rec.range;

  auto s = std::make_unique<live::LiveSession>(so);
  channel_index.clear();
  for (std::uint16_t id : rec.channels) {
    const record::Channel& ch = rec.reader->channels().at(id);
    const auto sc = rec.reader->schemas().find(ch.schema_id);
    live::FeedTopic t;
    t.name = ch.topic;
    t.encoding = ch.message_encoding;
    if (sc != rec.reader->schemas().end()) {
      t.schema_name = sc->second.name;
      t.schema = sc->second.data;
      t.schema_encoding = sc->second.encoding;
    } else {
      t.schema_encoding = "";
    }
    if (channel_index.size() <= id) channel_index.resize(id + 1u, -1);
    channel_index[id] = s->feed().add_channel(std::move(t));
  }
  // The recorded graph, when it is a cohort run's that loads; else the channels alone.
  const std::optional<GraphSpec> spec = recorded_graph(*rec.reader, rec.file, reg, {}, nullptr);
  live::GraphInfo g;
  g.graph_file = rec.file;
  if (spec) g = live::describe_graph(*spec, reg);
  s->describe(g, live::topic_edges(spec ? *spec : GraphSpec{}, s->feed().topics()));
  s->on_progress(recorded_progress(g));
  if (!start_and_print(*s, so.server, quiet, exit_code)) return nullptr;
  return s;
}

}  // namespace cohort
