#include "framework/live/live_server.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "framework/live/client_queue.h"
#include "framework/live/graph_schema.h"
#include "framework/live/static_files.h"

namespace cohort::live {
namespace {

using WsServer = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;
using Opcode = websocketpp::frame::opcode::value;

constexpr long kPollMs = 5;                        // the server takes the feed's batch this often [ms]
constexpr long kTimeMs = 20;                       // time frames at most this often [ms]
constexpr long kGraphMs = 500;                     // the live graph about this often [ms]
constexpr std::uint64_t kMaxStep = 1000000000ULL;  // ticks in one step request

std::vector<ServiceInfo> run_services(bool seek) {
  const std::string state =
      R"({"type":"object","properties":{"paused":{"type":"boolean"},"rate":{"type":"number"},)"
      R"("time_ns":{"type":"integer"}}})";
  std::vector<ServiceInfo> s = {
      {1, "pause", "cohort/Pause", R"({"type":"object"})", state},
      {2, "resume", "cohort/Resume", R"({"type":"object"})", state},
      {3, "step", "cohort/Step",
       R"({"type":"object","properties":{"ticks":{"type":"integer","minimum":1,"default":1}}})", state},
      {4, "rate", "cohort/Rate",
       R"({"type":"object","properties":{"rate":{"type":"number","minimum":0}},"required":["rate"]})", state},
  };
  if (seek)
    s.push_back(
        {5, "seek", "cohort/Seek",
         R"({"type":"object","properties":{"time_ns":{"type":"integer","minimum":0}},"required":["time_ns"]})",
         state});
  return s;
}

/// A short, printable rendering of what a client sent, for status messages.
std::string printable(const std::string& s) {
  std::string out;
  for (char c : s.substr(0, 64)) out += (c >= 0x20 && c < 0x7F) ? c : '?';
  return out;
}

/// A seek asked for and not answered yet.
struct PendingSeek {
  Hdl client;
  std::uint32_t service = 0, call = 0;
  std::uint64_t ticket = 0;
};

std::string state_json(const RunControl::State& s) {
  std::ostringstream o;
  o.precision(17);
  o << "{\"paused\":" << (s.paused ? "true" : "false") << ",\"rate\":" << s.rate
    << ",\"time_ns\":" << s.time_ns << "}";
  return o.str();
}

}  // namespace

std::vector<TopicEdges> topic_edges(const GraphSpec& spec, const std::vector<FeedTopic>& topics) {
  std::vector<TopicEdges> out;
  for (const FeedTopic& t : topics) {
    if (t.name.empty()) continue;
    TopicEdges e;
    e.topic = t.name;
    e.publishers.push_back(t.name.substr(0, t.name.find('.')));
    std::set<std::string> readers;
    for (const auto* list : {&spec.connections, &spec.external_connections})
      for (const ConnectionSpec& c : *list)
        if (c.from_component + "." + c.from_port == t.name) readers.insert(c.to_component);
    e.subscribers.assign(readers.begin(), readers.end());
    out.push_back(std::move(e));
  }
  return out;
}

struct LiveServer::Impl {
  struct Client {
    WsServer::connection_ptr con;
    ClientQueue queue;
    bool open = false;
  };

  LiveFeed& feed;
  RunControl& control;
  std::vector<TopicEdges> graph;
  LiveOptions opt;
  std::vector<ServiceInfo> services;
  std::string hello_info, hello_channels, hello_services, graph_update;
  // The live graph channel: topic index graph_topic (after the feed's), when served.
  int graph_topic = -1;
  std::string graph_schema;
  GraphMessage graph_message;
  std::function<void()> graph_prepare;
  bool graph_prepared = false;                            // server thread
  std::string graph_latest;                               // server thread
  std::chrono::steady_clock::time_point graph_sent_at{};  // server thread
  std::vector<std::uint64_t> client_dropped;              // server thread: by topic index
  std::vector<PendingSeek> pending_seeks;                 // server thread

  WsServer ws;
  std::thread thread;
  std::map<Hdl, Client, std::owner_less<Hdl>> clients;  // server thread only
  FeedBatch batch;                                      // server thread only
  std::string frame;                                    // server thread only: scratch
  std::int64_t time_sent = -1;                          // server thread only
  std::chrono::steady_clock::time_point time_sent_at{};
  std::uint16_t bound_port = 0;
  std::atomic<bool> stopping{false};
  std::atomic<std::uint64_t> connections{0}, refused{0}, dropped_by_clients{0};
  bool stopped = false;

  Impl(LiveFeed& f, RunControl& c, std::vector<TopicEdges> g, LiveOptions o)
      : feed(f), control(c), graph(std::move(g)), opt(std::move(o)) {}

  // --- sending -------------------------------------------------------------------------------
  bool slow(const Client& c) const { return c.con->get_buffered_amount() >= opt.client_queue_bytes; }

  /// Control messages (replies, status): small, sent unless the client is already slow (a
  /// client that never reads cannot make the server buffer replies without bound).
  void send_control(Client& c, const std::string& payload, Opcode op) {
    if (slow(c)) return;
    websocketpp::lib::error_code ec;
    (void)c.con->send(payload, op);
  }
  void status(Client& c, int level, const std::string& message) {
    send_control(c, status_json(level, message), websocketpp::frame::opcode::text);
  }

  void send_data(Client& c, const std::string& f) {
    websocketpp::lib::error_code ec;
    (void)c.con->send(f.data(), f.size(), websocketpp::frame::opcode::binary);
  }

  /// One sample of `topic` to a client subscribed to it: sent, or held while the client is slow.
  void send_sample(Client& c, int topic, std::int64_t stamp_ns, const void* data, std::size_t size) {
    const std::int64_t sub = c.queue.subscription(topic);
    if (sub < 0) return;
    frame.resize(kMessageDataHeader + size);
    put_message_data_header(static_cast<std::uint32_t>(sub),
                            static_cast<std::uint64_t>(std::max<std::int64_t>(stamp_ns, 0)), &frame[0]);
    if (size) std::memcpy(&frame[kMessageDataHeader], data, size);
    if (c.queue.holding(topic) || slow(c)) {
      if (c.queue.hold(topic, frame)) {
        ++dropped_by_clients;
        ++client_dropped[static_cast<std::size_t>(topic)];
      }
    } else {
      send_data(c, frame);
    }
  }
  void deliver(Client& c, const FeedSample& s) {
    send_sample(c, s.topic, s.stamp_ns, batch.bytes.data() + s.offset, s.size);
  }

  void release_held(Client& c) {
    if (!c.queue.holding_any()) return;
    c.queue.release([&](std::string_view f) {
      if (slow(c)) return false;
      (void)c.con->send(f.data(), f.size(), websocketpp::frame::opcode::binary);
      return true;
    });
  }

  void send_time() {
    const std::int64_t now = control.now_ns();
    const auto wall = std::chrono::steady_clock::now();
    if (now == time_sent || wall - time_sent_at < std::chrono::milliseconds(kTimeMs)) return;
    time_sent = now;
    time_sent_at = wall;
    const std::string t = time_frame(static_cast<std::uint64_t>(std::max<std::int64_t>(now, 0)));
    for (auto& [h, c] : clients)
      if (c.open) send_control(c, t, websocketpp::frame::opcode::binary);
  }

  // --- the feed ------------------------------------------------------------------------------
  void on_batch() {
    feed.take(batch);
    send_time();
    for (const FeedSample& s : batch.samples)
      for (auto& [h, c] : clients)
        if (c.open) deliver(c, s);
    for (auto& [h, c] : clients)
      if (c.open) release_held(c);
  }

  // --- the live graph ------------------------------------------------------------------------
  void build_graph_message() { graph_latest = graph_message(client_dropped); }
  void send_graph(Client& c) {
    send_sample(c, graph_topic, control.now_ns(), graph_latest.data(), graph_latest.size());
  }
  bool graph_watched() const {
    for (const auto& [h, c] : clients)
      if (c.open && c.queue.subscription(graph_topic) >= 0) return true;
    return false;
  }
  /// About every kGraphMs: a new message to every client subscribed to the graph channel (none
  /// is built while no client is).
  void on_graph_timer() {
    const auto wall = std::chrono::steady_clock::now();
    if (graph_topic < 0) return;
    if (!graph_prepared && wall - graph_sent_at >= std::chrono::milliseconds(kGraphMs - 2 * kPollMs)) {
      graph_prepared = true;
      if (graph_prepare) graph_prepare();
    }
    if (wall - graph_sent_at < std::chrono::milliseconds(kGraphMs)) return;
    graph_sent_at = wall;
    graph_prepared = false;
    if (!graph_watched()) return;
    build_graph_message();
    for (auto& [h, c] : clients)
      if (c.open) send_graph(c);
  }

  // --- seeks ---------------------------------------------------------------------------------
  /// Answers every seek the loop has done. Called before the batch is taken: the latest samples
  /// at the time reached are in it by then, and go out before the answer.
  std::vector<PendingSeek> finished_seeks() {
    std::vector<PendingSeek> done;
    for (std::size_t i = 0; i < pending_seeks.size();) {
      if (control.seek_finished(pending_seeks[i].ticket)) {
        done.push_back(pending_seeks[i]);
        pending_seeks.erase(pending_seeks.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
    return done;
  }
  void answer_seeks(const std::vector<PendingSeek>& done) {
    if (done.empty()) return;
    RunControl::State st = control.state();
    st.time_ns = control.seek_reached_ns();
    for (const PendingSeek& p : done) {
      auto it = clients.find(p.client);
      if (it == clients.end() || !it->second.open) continue;
      send_control(it->second, service_call_response(p.service, p.call, "json", state_json(st)),
                   websocketpp::frame::opcode::binary);
    }
  }
  /// At the end: the seeks the loop did not get to.
  void refuse_pending_seeks() {
    for (const PendingSeek& p : pending_seeks) {
      auto it = clients.find(p.client);
      if (it != clients.end() && it->second.open)
        send_control(it->second, service_call_failure_json(p.service, p.call, "seek: the run ended first"),
                     websocketpp::frame::opcode::text);
    }
    pending_seeks.clear();
  }

  void on_timer() {
    if (stopping.load()) return;
    arm_timer();  // first, so that a batch that throws does not end the polling
    const std::vector<PendingSeek> done = finished_seeks();
    on_batch();
    answer_seeks(done);
    on_graph_timer();
  }
  void arm_timer() {
    ws.set_timer(kPollMs, [this](const websocketpp::lib::error_code& ec) {
      if (!ec)
        guarded([&] {
          on_timer();
          return true;
        });
    });
  }

  // --- connections ---------------------------------------------------------------------------
  bool on_validate(Hdl h) {
    WsServer::connection_ptr con = ws.get_con_from_hdl(h);
    const auto& offered = con->get_requested_subprotocols();
    if (stopping.load() || clients.size() >= opt.max_clients) {
      con->set_status(websocketpp::http::status_code::service_unavailable);
      con->set_body("too many clients\n");
      ++refused;
      return false;
    }
    if (std::find(offered.begin(), offered.end(), kSubprotocol) == offered.end()) {
      con->set_status(websocketpp::http::status_code::bad_request);
      con->set_body(std::string("this server speaks the WebSocket subprotocol ") + kSubprotocol + "\n");
      ++refused;
      return false;
    }
    con->select_subprotocol(kSubprotocol);
    clients.emplace(h, Client{con, ClientQueue(client_dropped.size())});
    return true;
  }

  void on_open(Hdl h) {
    auto it = clients.find(h);
    if (it == clients.end()) return;
    Client& c = it->second;
    c.open = true;
    ++connections;
    websocketpp::lib::error_code ec;
    (void)c.con->send(hello_info, websocketpp::frame::opcode::text);
    (void)c.con->send(hello_channels, websocketpp::frame::opcode::text);
    (void)c.con->send(hello_services, websocketpp::frame::opcode::text);
    (void)c.con->send(time_frame(static_cast<std::uint64_t>(std::max<std::int64_t>(control.now_ns(), 0))),
                      websocketpp::frame::opcode::binary);
  }

  void on_gone(Hdl h) {
    auto it = clients.find(h);
    if (it == clients.end()) return;
    for (int t : it->second.queue.subscribed_topics())
      if (t != graph_topic) feed.want(t, -1);
    clients.erase(it);
    if (stopping.load() && clients.empty()) ws.stop();  // the last one has gone: done
  }

  void on_http(Hdl h) {
    WsServer::connection_ptr con = ws.get_con_from_hdl(h);
    con->append_header("X-Content-Type-Options", "nosniff");
    if (con->get_request().get_method() != "GET") {
      con->set_status(websocketpp::http::status_code::method_not_allowed);
      con->set_body("only GET\n");
      return;
    }
    const StaticFile f = resolve_static(opt.static_dir, con->get_resource());
    if (f.status == 200) {
      std::ifstream in(f.path, std::ios::binary);
      std::ostringstream body;
      body << in.rdbuf();
      if (in) {
        con->append_header("Content-Type", f.content_type);
        con->set_body(body.str());
        con->set_status(websocketpp::http::status_code::ok);
        return;
      }
    }
    const int code = f.status == 200 ? 404 : f.status;
    con->set_status(static_cast<websocketpp::http::status_code::value>(code));
    con->set_body(code == 403 ? "forbidden\n" : code == 400 ? "bad request\n" : "not found\n");
  }

  // --- what clients send ---------------------------------------------------------------------
  void on_message(Hdl h, WsServer::message_ptr msg) {
    auto it = clients.find(h);
    if (it == clients.end() || !it->second.open) return;
    Client& c = it->second;
    const std::string& payload = msg->get_payload();
    if (payload.size() > opt.max_text_bytes) {
      status(c, 2,
             "message of " + std::to_string(payload.size()) + " bytes ignored (at most " +
                 std::to_string(opt.max_text_bytes) + ")");
      return;
    }
    if (msg->get_opcode() == websocketpp::frame::opcode::text)
      on_text(c, payload);
    else
      on_binary(c, payload);
  }

  void on_text(Client& c, const std::string& text) {
    JsonValue v;
    std::string error;
    if (!parse_json(text, v, error)) return status(c, 2, "malformed JSON ignored: " + error);
    const JsonValue* op = v.get("op");
    if (op == nullptr || !op->is_string()) return status(c, 2, "message without a string \"op\" ignored");
    if (op->text == "subscribe") return on_subscribe(c, v);
    if (op->text == "unsubscribe") return on_unsubscribe(c, v);
    if (op->text == "subscribeConnectionGraph")
      return send_control(c, graph_update, websocketpp::frame::opcode::text);
    if (op->text == "unsubscribeConnectionGraph") return;  // the graph does not change during a run
    status(c, 1, "op \"" + printable(op->text) + "\" is not supported; ignored");
  }

  void on_subscribe(Client& c, const JsonValue& v) {
    std::vector<Subscription> subs;
    std::string error;
    if (!parse_subscribe(v, subs, error)) return status(c, 2, error);
    const auto& topics = feed.topics();
    for (const Subscription& s : subs) {
      const std::int64_t topic = static_cast<std::int64_t>(s.channel) - 1;
      const bool graph_channel = graph_topic >= 0 && topic == graph_topic;
      if (!graph_channel && (topic < 0 || topic >= static_cast<std::int64_t>(topics.size()) ||
                             topics[static_cast<std::size_t>(topic)].name.empty())) {
        status(c, 2, "subscribe: no channel " + std::to_string(s.channel));
        continue;
      }
      if (!c.queue.subscribe(s.id, static_cast<int>(topic), error)) {
        status(c, 2, error);
        continue;
      }
      if (graph_channel) {
        build_graph_message();  // from the latest snapshot, at once
        send_graph(c);
      } else {
        feed.want(static_cast<int>(topic), +1);
      }
    }
  }

  void on_unsubscribe(Client& c, const JsonValue& v) {
    std::vector<std::uint32_t> ids;
    std::string error;
    if (!parse_unsubscribe(v, ids, error)) return status(c, 2, error);
    for (std::uint32_t id : ids) {
      const int topic = c.queue.unsubscribe(id);
      if (topic < 0)
        status(c, 1, "unsubscribe: no subscription " + std::to_string(id));
      else if (topic != graph_topic)
        feed.want(topic, -1);
    }
  }

  void on_binary(Client& c, const std::string& data) {
    if (data.empty()) return status(c, 2, "empty binary message ignored");
    const auto op = static_cast<std::uint8_t>(data[0]);
    if (op == kServiceCallRequest) return on_service_call(c, data);
    if (op == kClientMessageData)
      return status(c, 2, "this server does not take client publishing (clientPublish)");
    status(c, 2, "unknown binary opcode " + std::to_string(op) + " ignored");
  }

  void on_service_call(Client& c, const std::string& data) {
    ServiceCallRequest req;
    if (!parse_service_call_request(data, req)) return status(c, 2, "malformed service call request ignored");
    auto fail = [&](const std::string& why) {
      send_control(c, service_call_failure_json(req.service, req.call, why),
                   websocketpp::frame::opcode::text);
    };
    const ServiceInfo* service = nullptr;
    for (const ServiceInfo& s : services)
      if (s.id == req.service) service = &s;
    if (service == nullptr) return fail("no service " + std::to_string(req.service));
    if (req.encoding != "json") return fail("requests are JSON (encoding \"json\")");
    JsonValue args;
    std::string error;
    if (req.payload.empty()) {
      args.kind = JsonValue::Kind::Object;
    } else if (!parse_json(req.payload, args, error) || !args.is_object()) {
      return fail("the request must be a JSON object" + (error.empty() ? std::string() : ": " + error));
    }
    if (service->name == "seek") return on_seek(c, req, args);
    if (!call(*service, args, error)) return fail(error);
    send_control(c, service_call_response(req.service, req.call, "json", state_json(control.state())),
                 websocketpp::frame::opcode::binary);
  }

  /// A seek is answered when the loop has done it (finished_seeks).
  void on_seek(Client& c, const ServiceCallRequest& req, const JsonValue& args) {
    const JsonValue* t = args.get("time_ns");
    std::string error;
    std::uint64_t ticket = 0;
    if (t == nullptr || !t->is_number() || !std::isfinite(t->number) || std::floor(t->number) != t->number ||
        std::fabs(t->number) > 9e15) {
      error = "seek: \"time_ns\" must be a whole number of nanoseconds from " +
              std::to_string(control.seek_start_ns()) + " to " + std::to_string(control.seek_end_ns());
    } else if ((ticket = control.seek(static_cast<std::int64_t>(t->number), error)) == 0) {
      error = "seek: " + error;
    }
    if (ticket == 0)
      return send_control(c, service_call_failure_json(req.service, req.call, error),
                          websocketpp::frame::opcode::text);
    for (auto& [h, cl] : clients)
      if (&cl == &c) pending_seeks.push_back({h, req.service, req.call, ticket});
  }

  bool call(const ServiceInfo& s, const JsonValue& args, std::string& error) {
    if (s.name == "pause") {
      control.pause();
    } else if (s.name == "resume") {
      control.resume();
    } else if (s.name == "step") {
      const JsonValue* t = args.get("ticks");
      double ticks = 1;
      if (t != nullptr) {
        if (!t->is_number() || std::floor(t->number) != t->number || t->number < 1 ||
            t->number > static_cast<double>(kMaxStep)) {
          error = "step: \"ticks\" must be a whole number from 1 to " + std::to_string(kMaxStep);
          return false;
        }
        ticks = t->number;
      }
      control.step(static_cast<std::uint64_t>(ticks));
    } else if (s.name == "rate") {
      const JsonValue* r = args.get("rate");
      if (r == nullptr || !r->is_number()) {
        error = "rate: \"rate\" must be a number >= 0";
        return false;
      }
      return control.set_rate(r->number, error);
    }
    return true;
  }

  // --- lifetime ------------------------------------------------------------------------------
  void configure() {
    ws.clear_access_channels(websocketpp::log::alevel::all);
    ws.clear_error_channels(websocketpp::log::elevel::all);
    ws.init_asio();
    ws.set_reuse_addr(true);
    ws.set_max_message_size(opt.max_frame_bytes);
    ws.set_max_http_body_size(64u << 10);
    ws.set_open_handshake_timeout(5000);
    ws.set_close_handshake_timeout(1000);
    ws.set_validate_handler([this](Hdl h) { return guarded([&] { return on_validate(h); }); });
    ws.set_open_handler([this](Hdl h) {
      guarded([&] {
        on_open(h);
        return true;
      });
    });
    ws.set_close_handler([this](Hdl h) {
      guarded([&] {
        on_gone(h);
        return true;
      });
    });
    ws.set_fail_handler([this](Hdl h) {
      guarded([&] {
        on_gone(h);
        return true;
      });
    });
    ws.set_http_handler([this](Hdl h) {
      guarded([&] {
        on_http(h);
        return true;
      });
    });
    ws.set_message_handler([this](Hdl h, WsServer::message_ptr m) {
      guarded([&] {
        on_message(h, m);
        return true;
      });
    });
  }

  /// A handler that throws (a closed connection, no memory) loses its one request, not the server.
  template <class F>
  bool guarded(F&& f) {
    try {
      return f();
    } catch (const std::exception&) {
      return false;
    }
  }

  void build_hello() {
    const auto& topics = feed.topics();
    services = run_services(control.seek_allowed());
    std::vector<ChannelInfo> channels;
    for (std::size_t k = 0; k < topics.size(); ++k)
      if (!topics[k].name.empty())
        channels.push_back({static_cast<std::uint32_t>(k + 1), topics[k].name, topics[k].schema_name,
                            topics[k].schema, topics[k].encoding, topics[k].schema_encoding});
    if (graph_message) {
      graph_topic = static_cast<int>(topics.size());
      channels.push_back({static_cast<std::uint32_t>(graph_topic + 1), kGraphTopic, kGraphSchemaName,
                          graph_schema, "json", "jsonschema"});
    }
    client_dropped.assign(topics.size() + (graph_message ? 1 : 0), 0);
    const auto session = std::chrono::duration_cast<std::chrono::nanoseconds>(
                             std::chrono::system_clock::now().time_since_epoch())
                             .count();
    hello_info = server_info_json(opt.name, std::to_string(session), opt.metadata);
    hello_channels = advertise_json(channels);
    hello_services = advertise_services_json(services);
    graph_update = connection_graph_json(graph, services, opt.name);
  }

  void listen() {
    websocketpp::lib::asio::error_code aec;
    const auto addr = websocketpp::lib::asio::ip::make_address(opt.address, aec);
    if (aec) throw std::runtime_error("live: \"" + opt.address + "\" is not an IP address");
    websocketpp::lib::error_code ec;
    ws.listen(websocketpp::lib::asio::ip::tcp::endpoint(addr, opt.port), ec);
    if (ec)
      throw std::runtime_error("live: cannot listen on " + opt.address + ":" + std::to_string(opt.port) +
                               ": " + ec.message());
    bound_port = ws.get_local_endpoint(aec).port();
    ws.start_accept(ec);
    if (ec) throw std::runtime_error("live: cannot accept connections: " + ec.message());
  }

  void run() {
    for (;;) {
      try {
        ws.run();
        return;
      } catch (const std::exception&) {
        if (stopping.load()) return;  // else keep serving
      }
    }
  }

  /// Sends what the feed holds, then closes every connection; a second later the io loop ends
  /// whatever is left.
  void close_all() {
    const std::vector<PendingSeek> done = finished_seeks();
    on_batch();  // what the run published last goes out before the close
    answer_seeks(done);
    refuse_pending_seeks();
    if (graph_topic >= 0) {  // and the graph as it ended
      build_graph_message();
      for (auto& [h, c] : clients)
        if (c.open) send_graph(c);
    }
    websocketpp::lib::error_code ec;
    ws.stop_listening(ec);
    for (auto& [h, c] : clients) c.con->close(websocketpp::close::status::going_away, "the run ended", ec);
    if (clients.empty()) return ws.stop();
    ws.set_timer(1000, [this](const websocketpp::lib::error_code&) { ws.stop(); });
  }
};

LiveServer::LiveServer(LiveFeed& feed, RunControl& control, std::vector<TopicEdges> graph,
                       LiveOptions options)
    : impl_(std::make_unique<Impl>(feed, control, std::move(graph), std::move(options))) {}

LiveServer::~LiveServer() {
  stop();
}

void LiveServer::serve_graph(std::string schema, std::function<void()> prepare, GraphMessage message) {
  impl_->graph_schema = std::move(schema);
  impl_->graph_prepare = std::move(prepare);
  impl_->graph_message = std::move(message);
}

void LiveServer::start() {
  Impl& m = *impl_;
  m.configure();
  m.build_hello();
  m.listen();
  m.arm_timer();
  m.thread = std::thread([&m] { m.run(); });
}

std::uint16_t LiveServer::port() const {
  return impl_->bound_port;
}

std::string LiveServer::url() const {
  const std::string& a = impl_->opt.address;
  const std::string host = a.find(':') != std::string::npos ? "[" + a + "]" : a;
  return "ws://" + host + ":" + std::to_string(impl_->bound_port);
}

void LiveServer::stop() {
  Impl& m = *impl_;
  if (m.stopped) return;
  m.stopped = true;
  m.control.release();
  if (!m.thread.joinable()) return;
  m.stopping.store(true);
  websocketpp::lib::asio::post(m.ws.get_io_service(), [&m] {
    m.guarded([&] {
      m.close_all();
      return true;
    });
  });
  m.thread.join();
}

LiveServer::Counts LiveServer::counts() const {
  Counts c;
  c.connections = impl_->connections.load();
  c.refused = impl_->refused.load();
  c.dropped = impl_->dropped_by_clients.load() + impl_->feed.dropped();
  return c;
}

}  // namespace cohort::live
