#include "framework/live/protocol.h"

#include <cmath>
#include <cstring>

#include "framework/live/json_writer.h"

namespace cohort::live {
namespace {

void put_u32(std::uint32_t v, char* out) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<char>((v >> (8 * i)) & 0xFF);
}

void put_u64(std::uint64_t v, char* out) {
  for (int i = 0; i < 8; ++i) out[i] = static_cast<char>((v >> (8 * i)) & 0xFF);
}

std::uint32_t get_u32(const char* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}

void string_array(JsonWriter& w, const std::vector<std::string>& items) {
  w.begin_array();
  for (const std::string& s : items) w.string(s);
  w.end_array();
}

}  // namespace

std::string server_info_json(const std::string& name, const std::string& session_id,
                             const std::vector<std::pair<std::string, std::string>>& metadata) {
  std::string out;
  JsonWriter w(out);
  w.begin_object().key("op").string("serverInfo").key("name").string(name);
  w.key("capabilities").raw(R"(["time","services","connectionGraph"])");
  w.key("supportedEncodings").raw(R"(["json"])");
  w.key("metadata").begin_object();
  for (const auto& [k, v] : metadata) w.key(k).string(v);
  w.end_object();
  w.key("sessionId").string(session_id).end_object();
  return out;
}

std::string advertise_json(const std::vector<ChannelInfo>& channels) {
  std::string out;
  JsonWriter w(out);
  w.begin_object().key("op").string("advertise").key("channels").begin_array();
  for (const ChannelInfo& c : channels)
    w.begin_object()
        .key("id")
        .unsigned_integer(c.id)
        .key("topic")
        .string(c.topic)
        .key("encoding")
        .string(c.encoding)
        .key("schemaName")
        .string(c.schema_name)
        .key("schemaEncoding")
        .string(c.schema_encoding)
        .key("schema")
        .string(c.schema)
        .end_object();
  w.end_array().end_object();
  return out;
}

namespace {
/// A service's request or response: JSON, described by a JSON Schema.
void service_message(JsonWriter& w, const std::string& schema_name, const std::string& schema) {
  w.begin_object()
      .key("encoding")
      .string("json")
      .key("schemaName")
      .string(schema_name)
      .key("schemaEncoding")
      .string("jsonschema")
      .key("schema")
      .string(schema)
      .end_object();
}
}  // namespace

std::string advertise_services_json(const std::vector<ServiceInfo>& services) {
  std::string out;
  JsonWriter w(out);
  w.begin_object().key("op").string("advertiseServices").key("services").begin_array();
  for (const ServiceInfo& s : services) {
    w.begin_object().key("id").unsigned_integer(s.id).key("name").string(s.name).key("type").string(s.type);
    service_message(w.key("request"), s.type + "_Request", s.request_schema);
    service_message(w.key("response"), s.type + "_Response", s.response_schema);
    // The ws-protocol's older fields, which some clients still read.
    w.key("requestSchema").string(s.request_schema).key("responseSchema").string(s.response_schema);
    w.end_object();
  }
  w.end_array().end_object();
  return out;
}

std::string status_json(int level, std::string_view message) {
  std::string out;
  JsonWriter(out)
      .begin_object()
      .key("op")
      .string("status")
      .key("level")
      .integer(level)
      .key("message")
      .string(message)
      .end_object();
  return out;
}

namespace {
/// {"name": topic, ids_key: [...]} for every topic with ids on that side.
void edges_array(JsonWriter& w, const std::vector<TopicEdges>& topics, const char* ids_key,
                 std::vector<std::string> TopicEdges::*ids) {
  w.begin_array();
  for (const TopicEdges& t : topics) {
    if ((t.*ids).empty()) continue;
    w.begin_object().key("name").string(t.topic).key(ids_key);
    string_array(w, t.*ids);
    w.end_object();
  }
  w.end_array();
}
}  // namespace

std::string connection_graph_json(const std::vector<TopicEdges>& topics,
                                  const std::vector<ServiceInfo>& services, const std::string& provider) {
  std::string out;
  JsonWriter w(out);
  w.begin_object().key("op").string("connectionGraphUpdate");
  edges_array(w.key("publishedTopics"), topics, "publisherIds", &TopicEdges::publishers);
  edges_array(w.key("subscribedTopics"), topics, "subscriberIds", &TopicEdges::subscribers);
  w.key("advertisedServices").begin_array();
  for (const ServiceInfo& s : services) {
    w.begin_object().key("name").string(s.name).key("providerIds");
    string_array(w, {provider});
    w.end_object();
  }
  w.end_array().key("removedTopics").raw("[]").key("removedServices").raw("[]").end_object();
  return out;
}

std::string service_call_failure_json(std::uint32_t service, std::uint32_t call, std::string_view message) {
  std::string out;
  JsonWriter(out)
      .begin_object()
      .key("op")
      .string("serviceCallFailure")
      .key("serviceId")
      .unsigned_integer(service)
      .key("callId")
      .unsigned_integer(call)
      .key("message")
      .string(message)
      .end_object();
  return out;
}

void put_message_data_header(std::uint32_t sub, std::uint64_t stamp_ns, char* out) {
  out[0] = 0x01;
  put_u32(sub, out + 1);
  put_u64(stamp_ns, out + 5);
}

std::string time_frame(std::uint64_t stamp_ns) {
  std::string out(9, '\0');
  out[0] = 0x02;
  put_u64(stamp_ns, &out[1]);
  return out;
}

std::string service_call_response(std::uint32_t service, std::uint32_t call, std::string_view encoding,
                                  std::string_view payload) {
  std::string out(13, '\0');
  out[0] = 0x03;
  put_u32(service, &out[1]);
  put_u32(call, &out[5]);
  put_u32(static_cast<std::uint32_t>(encoding.size()), &out[9]);
  out.append(encoding);
  out.append(payload);
  return out;
}

bool parse_service_call_request(std::string_view frame, ServiceCallRequest& out) {
  if (frame.size() < 13 || static_cast<std::uint8_t>(frame[0]) != kServiceCallRequest) return false;
  out.service = get_u32(frame.data() + 1);
  out.call = get_u32(frame.data() + 5);
  const std::uint32_t n = get_u32(frame.data() + 9);
  if (n > frame.size() - 13) return false;
  out.encoding.assign(frame.data() + 13, n);
  out.payload = frame.substr(13 + n);
  return true;
}

bool as_uint32(const JsonValue* v, std::uint32_t& out) {
  if (v == nullptr || !v->is_number()) return false;
  const double d = v->number;
  if (!(d >= 0) || d > 4294967295.0 || std::floor(d) != d) return false;
  out = static_cast<std::uint32_t>(d);
  return true;
}

bool parse_subscribe(const JsonValue& msg, std::vector<Subscription>& out, std::string& error) {
  const JsonValue* subs = msg.get("subscriptions");
  if (subs == nullptr || !subs->is_array()) {
    error = "subscribe: \"subscriptions\" must be an array";
    return false;
  }
  for (const JsonValue& s : subs->items) {
    Subscription sub;
    if (!as_uint32(s.get("id"), sub.id) || !as_uint32(s.get("channelId"), sub.channel)) {
      error = "subscribe: each subscription needs a whole-number \"id\" and \"channelId\"";
      return false;
    }
    out.push_back(sub);
  }
  return true;
}

bool parse_unsubscribe(const JsonValue& msg, std::vector<std::uint32_t>& out, std::string& error) {
  const JsonValue* ids = msg.get("subscriptionIds");
  if (ids == nullptr || !ids->is_array()) {
    error = "unsubscribe: \"subscriptionIds\" must be an array";
    return false;
  }
  for (const JsonValue& id : ids->items) {
    std::uint32_t v = 0;
    if (!as_uint32(&id, v)) {
      error = "unsubscribe: subscription ids must be whole numbers";
      return false;
    }
    out.push_back(v);
  }
  return true;
}

}  // namespace cohort::live
