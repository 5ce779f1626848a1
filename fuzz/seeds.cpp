#include "fuzz/seeds.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "framework/record/mcap_reader.h"
#include "tests/support/ws_client.h"
#include "tools/report/known_types.h"

namespace cohort::fuzz {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

Bytes read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

Bytes text(const std::string& s) {
  return Bytes(s.begin(), s.end());
}

/// Every file under `dir` ending in `ext`, in a fixed order.
std::vector<fs::path> files(const fs::path& dir, const std::string& ext) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

/// A recording whole, cut at a third and at two thirds, and with a byte flipped in its middle.
void add_recording(const Bytes& whole, std::vector<Bytes>& out) {
  out.push_back(whole);
  out.emplace_back(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(whole.size() / 3));
  out.emplace_back(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(whole.size() * 2 / 3));
  Bytes flipped = whole;
  if (!flipped.empty()) flipped[flipped.size() / 2] ^= 0x5a;
  out.push_back(flipped);
}

/// The first few messages of each channel of a recording, as cdr_message inputs: the index of
/// the channel's type among the registered message types, then the bytes.
void add_messages(const fs::path& recording, std::vector<Bytes>& out) {
  const auto& types = report::registered_types();
  record::McapReader reader;
  if (!reader.open(recording.string())) return;
  std::map<std::uint16_t, int> taken;
  auto cursor = reader.messages();
  while (const record::Message* m = cursor.next()) {
    if (taken[m->channel_id]++ >= 3) continue;
    const auto& ch = reader.channels().at(m->channel_id);
    const auto s = reader.schemas().find(ch.schema_id);
    if (s == reader.schemas().end()) continue;
    const auto t = types.find(s->second.name);
    if (t == types.end()) continue;
    Bytes in = {static_cast<std::uint8_t>(std::distance(types.begin(), t))};
    in.insert(in.end(), m->data, m->data + m->size);
    out.push_back(in);
  }
}

std::vector<Bytes> overrides() {
  return {text("nmpfc_1.lambda_a=250"),
          text("clock.step=0.002\nclock.duration=1"),
          text("plant.robots=[[1, 0.5, 0.5, 0.0], [2, -1, 1, 3.1]]"),
          text("nmpfc_2.walls=[-6, -4, 6, 4]\nvision_1.noise=true"),
          text("estimator_3.mode=best_ball"),
          text("plant.kicks=[[1.0, 2.0, -1.0]]\nclock.seed=99")};
}

/// A service call request frame (opcode 2): service, call, encoding, payload.
Bytes service_call(std::uint32_t service, std::uint32_t call, const std::string& encoding,
                   const std::string& payload) {
  Bytes f = {2};
  auto u32 = [&f](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) f.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  u32(service);
  u32(call);
  u32(static_cast<std::uint32_t>(encoding.size()));
  f.insert(f.end(), encoding.begin(), encoding.end());
  f.insert(f.end(), payload.begin(), payload.end());
  return f;
}

std::vector<Bytes> live_inputs() {
  auto with = [](std::uint8_t kind, Bytes b) {
    b.insert(b.begin(), kind);
    return b;
  };
  return {with(0, text(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":3}]})")),
          with(0, text(R"({"op":"unsubscribe","subscriptionIds":[1,2]})")),
          with(0, text(R"({"op":"subscribe","subscriptions":[{"id":4294967295,"channelId":1e3}]})")),
          with(1, service_call(1, 7, "json", R"({"time_ns": 2500000000})")),
          with(1, service_call(3, 8, "json", R"({"rate": 0.5})")),
          with(2, text("/index.html?x=1")),
          with(2, text("/%2e%2e/%2e%2e/etc/passwd")),
          with(2, text("/src/../index.html"))};
}

/// A client's WebSocket frame of `opcode` carrying `payload` (tests/support/ws_client.h).
Bytes ws_frame(std::uint8_t opcode, const Bytes& payload) {
  return text(testing::ws_client_frame(
      opcode, std::string_view(reinterpret_cast<const char*>(payload.data()), payload.size())));
}

/// live_session inputs: 0 then frames after the handshake, or 1 then a whole HTTP request.
std::vector<Bytes> live_sessions() {
  auto session = [](std::vector<Bytes> frames) {
    Bytes b = {0};
    for (const Bytes& f : frames) b.insert(b.end(), f.begin(), f.end());
    return b;
  };
  auto json = [](const std::string& s) { return ws_frame(1, text(s)); };
  auto call = [](std::uint32_t service, const std::string& args) {
    return ws_frame(2, service_call(service, service * 10, "json", args));
  };
  Bytes http = text("GET /index.html HTTP/1.1\r\nHost: x\r\n\r\n");
  http.insert(http.begin(), 1);
  return {
      session({json(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1},{"id":2,"channelId":3}]})"),
               json(R"({"op":"subscribeConnectionGraph"})"),
               json(R"({"op":"unsubscribe","subscriptionIds":[1]})")}),
      session({call(1, "{}"), call(3, R"({"ticks": 5})"), call(4, R"({"rate": 2})"), call(2, "")}),
      session({call(5, R"({"time_ns": 2500000000})"), call(5, R"({"time_ns": -1})"), call(9, "{}")}),
      session({ws_frame(9, text("ping")), ws_frame(2, Bytes{1, 0, 0, 0}), ws_frame(8, Bytes{0x03, 0xE8})}),
      session({json(std::string(200, ' ') + "{}")}),
      http};
}

}  // namespace

std::map<std::string, std::vector<Bytes>> seeds(const std::string& source_dir) {
  const fs::path top(source_dir);
  std::map<std::string, std::vector<Bytes>> s;
  for (const fs::path& p : files(top / "graphs", ".yaml")) s["graph_text"].push_back(read_file(p));
  for (const fs::path& p : files(top / "tests" / "graphs", ".yaml")) s["graph_text"].push_back(read_file(p));
  s["graph_overrides"] = overrides();
  for (const fs::path& p : files(top / "recordings" / "reference", ".mcap")) {
    add_recording(read_file(p), s["mcap_file"]);
    add_messages(p, s["cdr_message"]);
  }
  s["live_input"] = live_inputs();
  s["live_session"] = live_sessions();
  return s;
}

}  // namespace cohort::fuzz
