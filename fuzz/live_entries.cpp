// The live server's input: what a WebSocket client sends and what an HTTP client asks for.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "framework/live/json_value.h"
#include "framework/live/protocol.h"
#include "framework/live/static_files.h"
#include "fuzz/entries.h"

namespace cohort::fuzz {
namespace {

void text_frame(std::string_view text) {
  live::JsonValue v;
  std::string error;
  if (!live::parse_json(text, v, error)) return;
  std::vector<live::Subscription> subs;
  (void)live::parse_subscribe(v, subs, error);
  std::vector<std::uint32_t> ids;
  (void)live::parse_unsubscribe(v, ids, error);
}

void binary_frame(std::string_view frame) {
  live::ServiceCallRequest req;
  if (!live::parse_service_call_request(frame, req)) return;
  check(req.payload.data() >= frame.data() &&
            req.payload.data() + req.payload.size() <= frame.data() + frame.size(),
        "a service call's payload points outside its frame");
  live::JsonValue args;
  std::string error;
  (void)live::parse_json(req.payload, args, error);
}

/// The page's directory: the shipped web sources (any directory with files does).
const std::string& root() {
  static const std::string r = std::filesystem::weakly_canonical(COHORT_SOURCE_DIR "/web").string();
  return r;
}

void http_target(const std::string& resource) {
  const live::StaticFile f = live::resolve_static(root(), resource);
  if (f.status != 200) return;
  const std::string served = std::filesystem::weakly_canonical(f.path).string();
  check(served.compare(0, root().size() + 1, root() + "/") == 0,
        "a static file served from outside its directory");
}

}  // namespace

void live_input(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const std::string_view rest(reinterpret_cast<const char*>(data + 1), size - 1);
  switch (data[0] % 3) {
    case 0: return text_frame(rest);
    case 1: return binary_frame(rest);
    default: return http_target(std::string(rest));
  }
}

}  // namespace cohort::fuzz
