// foxglove.websocket.v1, the messages cohort's live server sends and reads (the protocol's spec is
// docs/spec.md of the foxglove/ws-protocol repository). Pure functions: JSON text and binary frames
// in, frames out; the server (live_server.h) decides when to send what.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "framework/live/json_value.h"

namespace cohort::live {

/// The WebSocket subprotocol a client must offer.
inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";

/// One channel as advertised: a topic of the running graph (or of a recording).
struct ChannelInfo {
  std::uint32_t id = 0;
  std::string topic;                       ///< "component.port"
  std::string schema_name;                 ///< the message's IDL name, e.g. "cohort::msgs::Scalar"
  std::string schema;                      ///< its schema text, e.g. OMG IDL
  std::string encoding = "cdr";            ///< of the messages
  std::string schema_encoding = "omgidl";  ///< of the schema
};

/// One service as advertised; requests and responses are JSON objects (encoding "json") whose
/// JSON Schemas are given here.
struct ServiceInfo {
  std::uint32_t id = 0;
  std::string name;             ///< "pause", "resume", "step", "rate", "seek"
  std::string type;             ///< "cohort/Pause", ...
  std::string request_schema;   ///< JSON Schema text
  std::string response_schema;  ///< JSON Schema text
};

/// Who publishes and who reads one topic (ids are component names).
struct TopicEdges {
  std::string topic;
  std::vector<std::string> publishers;
  std::vector<std::string> subscribers;
};

// --- server to client, JSON ------------------------------------------------------------------
/// serverInfo with capabilities time, services, connectionGraph and supportedEncodings ["json"].
std::string server_info_json(const std::string& name, const std::string& session_id,
                             const std::vector<std::pair<std::string, std::string>>& metadata);
std::string advertise_json(const std::vector<ChannelInfo>& channels);
std::string advertise_services_json(const std::vector<ServiceInfo>& services);
/// status; level 0 info, 1 warning, 2 error.
std::string status_json(int level, std::string_view message);
/// connectionGraphUpdate listing every topic's publishers and subscribers and the services
/// (provided by `provider`); nothing removed.
std::string connection_graph_json(const std::vector<TopicEdges>& topics,
                                  const std::vector<ServiceInfo>& services, const std::string& provider);
std::string service_call_failure_json(std::uint32_t service, std::uint32_t call, std::string_view message);

// --- server to client, binary ----------------------------------------------------------------
/// Bytes of a Message Data frame before the payload: opcode 0x01, subscription id, timestamp.
inline constexpr std::size_t kMessageDataHeader = 13;
/// Writes the Message Data header for subscription `sub` at `stamp_ns` [ns] into out[0..13).
void put_message_data_header(std::uint32_t sub, std::uint64_t stamp_ns, char* out);
/// A Time frame (opcode 0x02) at `stamp_ns` [ns].
std::string time_frame(std::uint64_t stamp_ns);
/// A Service Call Response frame (opcode 0x03).
std::string service_call_response(std::uint32_t service, std::uint32_t call, std::string_view encoding,
                                  std::string_view payload);

// --- client to server ------------------------------------------------------------------------
/// Binary opcodes clients send.
inline constexpr std::uint8_t kClientMessageData = 0x01;
inline constexpr std::uint8_t kServiceCallRequest = 0x02;

struct ServiceCallRequest {
  std::uint32_t service = 0;
  std::uint32_t call = 0;
  std::string encoding;
  std::string_view payload;  ///< points into the frame
};
/// Reads a Service Call Request frame (opcode included); false when it is too short or its
/// encoding length runs past the end.
bool parse_service_call_request(std::string_view frame, ServiceCallRequest& out);

struct Subscription {
  std::uint32_t id = 0;
  std::uint32_t channel = 0;
};
/// The subscriptions of a `subscribe` message; false with a reason when malformed.
bool parse_subscribe(const JsonValue& msg, std::vector<Subscription>& out, std::string& error);
/// The subscription ids of an `unsubscribe` message; false with a reason when malformed.
bool parse_unsubscribe(const JsonValue& msg, std::vector<std::uint32_t>& out, std::string& error);
/// A JSON number that is a whole number in [0, 2^32); false otherwise.
bool as_uint32(const JsonValue* v, std::uint32_t& out);

}  // namespace cohort::live
