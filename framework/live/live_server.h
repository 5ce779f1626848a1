// The live server: HTTP + WebSocket (foxglove.websocket.v1) in a thread of its own, fed by a
// LiveFeed (the sink subscribed to every topic) and acting on the run through a RunControl.
//
// What a client gets: serverInfo (capabilities time, services, connectionGraph), one channel
// per topic ("component.port", encoding cdr, schemaName the message's IDL name, schemaEncoding
// omgidl, the IDL text; a dry replay's channels as recorded) and the services pause, resume,
// step ({"ticks": N}) and rate ({"rate": R}), JSON in and out, and seek ({"time_ns": N}) when
// the run control allows seeking (a replay). Message Data frames carry the recorder's CDR bytes,
// stamped with simulated time [ns]; Time frames carry the latest tick's time, at most every
// 20 ms. The connection graph names components: each topic is published by its component and
// read by the components whose inputs are connected to it.
//
// With serve_graph(), one more channel, /cohort/graph (encoding json, schemaEncoding jsonschema):
// a message from the given function goes to a client when it subscribes, then about every half
// second and once more at the end (graph_schema.h).
//
// A seek is answered once the loop has done it (RunControl::seek_finished), after the latest
// sample of every channel at the time reached has been sent.
//
// Robustness: bound to 127.0.0.1 unless told otherwise; at most max_clients WebSocket clients
// (more get HTTP 503); a client must offer the subprotocol (else HTTP 400); malformed JSON,
// unknown ops, unknown binary opcodes and text frames over max_text_bytes are answered with a
// status message and ignored; a frame over max_frame_bytes closes that connection (1009, the
// bytes are not buffered); HTTP GET serves regular files of one directory only
// (static_files.h), nothing else of the host.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/graph_spec.h"
#include "framework/live/live_feed.h"
#include "framework/live/protocol.h"
#include "framework/live/run_control.h"

namespace cohort::live {

struct LiveOptions {
  std::string address = "127.0.0.1";  ///< address to bind (an IPv4 or IPv6 literal)
  std::uint16_t port = 8765;          ///< 0: any free port (see LiveServer::port())
  std::string static_dir;             ///< HTTP GET serves files from here; "": nothing (404)
  std::size_t max_clients = 16;       ///< WebSocket clients at once
  /// Bytes a client's socket may have waiting before its samples are held, latest per channel.
  std::size_t client_queue_bytes = 1u << 20;
  std::size_t max_text_bytes = 64u << 10;  ///< larger client messages: status, ignored [bytes]
  std::size_t max_frame_bytes = 1u << 20;  ///< larger client frames close the connection [bytes]
  std::string name = "cohort";             ///< serverInfo name
  std::vector<std::pair<std::string, std::string>> metadata;  ///< serverInfo metadata
};

/// Who publishes and who reads each topic of `topics` (by index, names empty where not
/// subscribed), from the graph's connections (those out of external channels too).
std::vector<TopicEdges> topic_edges(const GraphSpec& spec, const std::vector<FeedTopic>& topics);

class LiveServer {
 public:
  /// `feed` must be subscribed to its topics already and outlive the server; so must `control`.
  LiveServer(LiveFeed& feed, RunControl& control, std::vector<TopicEdges> graph, LiveOptions options);
  /// Calls stop().
  ~LiveServer();
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  /// The live graph's message, built on the server thread; `client_dropped` are the samples that
  /// slow clients missed so far, by topic index.
  using GraphMessage = std::function<std::string(const std::vector<std::uint64_t>& client_dropped)>;
  /// Before start(): serves the channel /cohort/graph with this JSON Schema and messages;
  /// `prepare` is called on the server thread about 10 ms before each message is built (to ask
  /// the loop for fresh counts).
  void serve_graph(std::string schema, std::function<void()> prepare, GraphMessage message);

  /// Binds, listens and starts the server thread. Throws std::runtime_error when the address
  /// cannot be bound.
  void start();
  /// The port listened on (the one chosen when LiveOptions::port was 0).
  std::uint16_t port() const;
  /// "ws://ADDRESS:PORT" (IPv6 addresses in brackets).
  std::string url() const;
  /// Releases the run control, closes every connection and joins the server thread (at most
  /// about a second). Call after the run loop has returned. Idempotent.
  void stop();

  struct Counts {
    std::uint64_t connections = 0;  ///< WebSocket clients accepted so far
    std::uint64_t refused = 0;      ///< handshakes refused (limit, subprotocol)
    std::uint64_t dropped = 0;      ///< samples replaced by newer ones before a client got them
  };
  /// Thread-safe.
  Counts counts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cohort::live
