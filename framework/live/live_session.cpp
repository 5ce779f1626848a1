#include "framework/live/live_session.h"

#include <algorithm>

#include "framework/live/graph_json.h"
#include "framework/live/graph_schema.h"

namespace cohort::live {

LiveSession::LiveSession(SessionOptions options)
    : opt_(std::move(options)),
      control_(std::make_unique<RunControl>(opt_.rate, opt_.rate_fixed, opt_.stop)) {
  if (opt_.seek_range)
    control_->allow_seek(opt_.seek_range->first, opt_.seek_range->second, opt_.no_seek_back);
}

LiveSession::~LiveSession() {
  finish();
}

void LiveSession::describe(GraphInfo graph, std::vector<TopicEdges> edges) {
  graph_ = std::move(graph);
  edges_ = std::move(edges);
}

void LiveSession::start() {
  feed_.set_start(opt_.start_ns);
  describe_topics(graph_, feed_.topics());
  server_ = std::make_unique<LiveServer>(feed_, *control_, edges_, opt_.server);
  server_->serve_graph(
      graph_json_schema(), [this] { snapshots_.request(); },
      [this](const std::vector<std::uint64_t>& client_dropped) { return graph_message(client_dropped); });
  server_->start();
}

std::uint16_t LiveSession::port() const {
  return server_->port();
}

std::string LiveSession::ws_url() const {
  return server_->url();
}

std::string LiveSession::page_url() const {
  const std::string ws = server_->url();
  return "http://" + ws.substr(ws.find("://") + 3) + "/";
}

LiveServer::Counts LiveSession::counts() const {
  return server_->counts();
}

void LiveSession::snapshot(std::int64_t now_ns) {
  RunSnapshot& s = scratch_;
  s.time_ns = now_ns;
  s.start_ns = opt_.start_ns;
  feed_.summarize(now_ns, s.topics);
  if (progress_) progress_(now_ns, s.components);
  s.dropped.assign(feed_.topics().size(), 0);
  for (const Drops& d : drops_) d(s.dropped);
  snapshots_.publish(s);
}

void LiveSession::end_seek(std::int64_t next_ns) {
  feed_.end_seek();
  // The latest tick run (the ticks stop at the one at or before the time sought); a dry replay
  // stands at the time sought itself.
  std::int64_t reached = seek_target_ns_;
  if (opt_.step_ns > 0)
    reached = std::max(std::min(reached, next_ns - opt_.step_ns), std::min(reached, opt_.start_ns));
  snapshot(reached);
  control_->seek_done(reached);
}

GateAction LiveSession::gate(std::int64_t next_ns, double& rate) {
  if (!control_->attention() && !snapshots_.requested()) return control_->before_tick(next_ns, rate);
  if (control_->seeking())
    end_seek(next_ns);
  else
    snapshot(control_->now_ns());  // the ticks run so far, before the run control may hold the loop
  const GateAction a = control_->before_tick(next_ns, rate);
  if (a.seek_ns) {
    feed_.begin_seek();
    seek_target_ns_ = *a.seek_ns;
  }
  return a;
}

void LiveSession::finish() {
  if (finished_) return;
  finished_ = true;
  if (!server_) return;
  snapshot(control_->now_ns());
  server_->stop();
}

std::string LiveSession::graph_message(const std::vector<std::uint64_t>& client_dropped) {
  const RunSnapshot s = snapshots_.latest();
  GraphMessageParts parts;
  parts.graph = &graph_;
  parts.snapshot = &s;
  parts.state = control_->state();
  parts.client_dropped = &client_dropped;
  if (opt_.seek_range) parts.replay = opt_.seek_range;
  return graph_message_json(parts);
}

}  // namespace cohort::live
