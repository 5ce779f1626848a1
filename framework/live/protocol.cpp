#include "framework/live/protocol.h"

#include <cmath>
#include <cstring>

#include "framework/core/serialize.h"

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

void append_string_array(std::string& out, const std::vector<std::string>& items) {
  out += '[';
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out += ',';
    append_json_string(out, items[i]);
  }
  out += ']';
}

void append_uint(std::string& out, std::uint64_t v) {
  out += std::to_string(v);
}

}  // namespace

std::string server_info_json(const std::string& name, const std::string& session_id,
                             const std::vector<std::pair<std::string, std::string>>& metadata) {
  std::string out = "{\"op\":\"serverInfo\",\"name\":";
  append_json_string(out, name);
  out += ",\"capabilities\":[\"time\",\"services\",\"connectionGraph\"],\"supportedEncodings\":[\"json\"]";
  out += ",\"metadata\":{";
  for (std::size_t i = 0; i < metadata.size(); ++i) {
    if (i) out += ',';
    append_json_string(out, metadata[i].first);
    out += ':';
    append_json_string(out, metadata[i].second);
  }
  out += "},\"sessionId\":";
  append_json_string(out, session_id);
  out += '}';
  return out;
}

std::string advertise_json(const std::vector<ChannelInfo>& channels) {
  std::string out = "{\"op\":\"advertise\",\"channels\":[";
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const ChannelInfo& c = channels[i];
    if (i) out += ',';
    out += "{\"id\":";
    append_uint(out, c.id);
    out += ",\"topic\":";
    append_json_string(out, c.topic);
    out += ",\"encoding\":";
    append_json_string(out, c.encoding);
    out += ",\"schemaName\":";
    append_json_string(out, c.schema_name);
    out += ",\"schemaEncoding\":";
    append_json_string(out, c.schema_encoding);
    out += ",\"schema\":";
    append_json_string(out, c.schema);
    out += '}';
  }
  out += "]}";
  return out;
}

std::string advertise_services_json(const std::vector<ServiceInfo>& services) {
  std::string out = "{\"op\":\"advertiseServices\",\"services\":[";
  for (std::size_t i = 0; i < services.size(); ++i) {
    const ServiceInfo& s = services[i];
    if (i) out += ',';
    out += "{\"id\":";
    append_uint(out, s.id);
    out += ",\"name\":";
    append_json_string(out, s.name);
    out += ",\"type\":";
    append_json_string(out, s.type);
    out += ",\"request\":{\"encoding\":\"json\",\"schemaName\":";
    append_json_string(out, s.type + "_Request");
    out += ",\"schemaEncoding\":\"jsonschema\",\"schema\":";
    append_json_string(out, s.request_schema);
    out += "},\"response\":{\"encoding\":\"json\",\"schemaName\":";
    append_json_string(out, s.type + "_Response");
    out += ",\"schemaEncoding\":\"jsonschema\",\"schema\":";
    append_json_string(out, s.response_schema);
    out += "},\"requestSchema\":";
    append_json_string(out, s.request_schema);
    out += ",\"responseSchema\":";
    append_json_string(out, s.response_schema);
    out += '}';
  }
  out += "]}";
  return out;
}

std::string status_json(int level, std::string_view message) {
  std::string out = "{\"op\":\"status\",\"level\":";
  out += std::to_string(level);
  out += ",\"message\":";
  append_json_string(out, message);
  out += '}';
  return out;
}

std::string connection_graph_json(const std::vector<TopicEdges>& topics,
                                  const std::vector<ServiceInfo>& services, const std::string& provider) {
  std::string out = "{\"op\":\"connectionGraphUpdate\",\"publishedTopics\":[";
  bool first = true;
  for (const TopicEdges& t : topics) {
    if (t.publishers.empty()) continue;
    if (!first) out += ',';
    first = false;
    out += "{\"name\":";
    append_json_string(out, t.topic);
    out += ",\"publisherIds\":";
    append_string_array(out, t.publishers);
    out += '}';
  }
  out += "],\"subscribedTopics\":[";
  first = true;
  for (const TopicEdges& t : topics) {
    if (t.subscribers.empty()) continue;
    if (!first) out += ',';
    first = false;
    out += "{\"name\":";
    append_json_string(out, t.topic);
    out += ",\"subscriberIds\":";
    append_string_array(out, t.subscribers);
    out += '}';
  }
  out += "],\"advertisedServices\":[";
  for (std::size_t i = 0; i < services.size(); ++i) {
    if (i) out += ',';
    out += "{\"name\":";
    append_json_string(out, services[i].name);
    out += ",\"providerIds\":";
    append_string_array(out, {provider});
    out += '}';
  }
  out += "],\"removedTopics\":[],\"removedServices\":[]}";
  return out;
}

std::string service_call_failure_json(std::uint32_t service, std::uint32_t call, std::string_view message) {
  std::string out = "{\"op\":\"serviceCallFailure\",\"serviceId\":";
  append_uint(out, service);
  out += ",\"callId\":";
  append_uint(out, call);
  out += ",\"message\":";
  append_json_string(out, message);
  out += '}';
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
