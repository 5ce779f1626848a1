// One live run: the feed, the run control, the live graph and the server, wired together, and
// the gate the run loop consults before each tick (or, in a dry replay, each message). Knows no
// executor: who owns the loop passes what the graph channel needs through the callbacks below;
// executor_feed.h does that for a graph run by an Executor.
//
//   LiveSession s(options);
//   serve_executor(s, ex, registry);  s.start();   // or s.describe(...), s.on_progress(...) by hand
//   ro.gate = session_gate(s, ex);
//   ex.run(ro);  s.finish();
//
// The gate costs the loop two relaxed atomic loads per tick unless a service asked for something
// or the server wants a snapshot for the graph channel (about every half second), which it then
// takes on the loop thread: the counts, each component's progress and the drops of others.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "framework/core/run_gate.h"
#include "framework/live/graph_info.h"
#include "framework/live/live_feed.h"
#include "framework/live/live_server.h"
#include "framework/live/run_control.h"
#include "framework/live/run_snapshot.h"

namespace cohort::live {

struct SessionOptions {
  LiveOptions server;
  double rate = 0;                          ///< the run's pace (0: as fast as possible)
  bool rate_fixed = false;                  ///< a wall-clock run
  const std::atomic<bool>* stop = nullptr;  ///< the run's stop flag
  std::int64_t step_ns = 0;                 ///< the loop's tick [ns]; 0: it has none (a dry replay)
  std::int64_t start_ns = 0;                ///< time of the run's first tick [ns]
  /// A replay: seeks allowed within [first, second] [ns], backwards refused with no_seek_back
  /// unless that is empty.
  std::optional<std::pair<std::int64_t, std::int64_t>> seek_range;
  std::string no_seek_back;
};

class LiveSession {
 public:
  /// Loop thread: each component's progress at now_ns [ns], in GraphInfo's component order.
  using Progress = std::function<void(std::int64_t now_ns, std::vector<ComponentProgress>& out)>;
  /// Loop thread: adds samples dropped downstream of the loop to `by_topic` (sized to the topics).
  using Drops = std::function<void(std::vector<std::uint64_t>& by_topic)>;

  explicit LiveSession(SessionOptions options);
  ~LiveSession();
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  /// The sink to subscribe (or whose channels to add) before start().
  LiveFeed& feed() { return feed_; }
  RunControl& control() { return *control_; }

  /// Before start(): the graph the graph channel describes, and who publishes and reads each topic.
  void describe(GraphInfo graph, std::vector<TopicEdges> edges);
  void on_progress(Progress p) { progress_ = std::move(p); }
  void add_drops(Drops d) { drops_.push_back(std::move(d)); }

  /// Binds and starts serving; throws std::runtime_error when the address cannot be bound.
  void start();
  /// The port listened on.
  std::uint16_t port() const;
  /// "ws://ADDR:PORT" and "http://ADDR:PORT/".
  std::string ws_url() const;
  std::string page_url() const;
  LiveServer::Counts counts() const;

  /// Loop thread: the gate before the tick (or message) at next_ns [ns].
  GateAction gate(std::int64_t next_ns, double& rate);
  /// After the run loop returned, on its thread: the last snapshot, then the server closes every
  /// connection and stops. Idempotent.
  void finish();

 private:
  void snapshot(std::int64_t now_ns);
  void end_seek(std::int64_t next_ns);
  std::string graph_message(const std::vector<std::uint64_t>& client_dropped);

  SessionOptions opt_;
  LiveFeed feed_;
  std::unique_ptr<RunControl> control_;
  SnapshotExchange snapshots_;
  GraphInfo graph_;
  std::vector<TopicEdges> edges_;
  Progress progress_;
  std::vector<Drops> drops_;
  std::unique_ptr<LiveServer> server_;
  RunSnapshot scratch_;  // loop thread
  std::int64_t seek_target_ns_ = 0;
  bool finished_ = false;
};

}  // namespace cohort::live
