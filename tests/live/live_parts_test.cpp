// The live server's parts alone, and a LiveServer in process with a raw TCP WebSocket client
// that subscribes and never reads: its samples are held (latest per channel, the rest counted as
// dropped) and the feed, on the loop's side, never waits for it.
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "framework/core/msg.h"
#include "framework/core/msg_type.h"
#include "framework/live/client_queue.h"
#include "framework/live/json_value.h"
#include "framework/live/live_server.h"
#include "framework/live/protocol.h"
#include "framework/live/run_control.h"
#include "framework/live/static_files.h"
#include "tests/support/ws_client.h"

namespace cohort::live {
namespace {

using testing::connect_loopback;
using testing::send_all;
using testing::ws_client_frame;
using testing::ws_upgrade;

struct Blob {
  std::array<double, 512> v{};  // 4 kB a sample
  COHORT_MESSAGE("cohort::test::Blob", v)
};

TEST(LiveJson, ReadsWhatClientsSend) {
  JsonValue v;
  std::string error;
  ASSERT_TRUE(parse_json(
      R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3}],"s":"a\u00e9\ud83d\ude00"})", v, error))
      << error;
  EXPECT_EQ(v.get("op")->text, "subscribe");
  std::vector<Subscription> subs;
  ASSERT_TRUE(parse_subscribe(v, subs, error));
  ASSERT_EQ(subs.size(), 1u);
  EXPECT_EQ(subs[0].channel, 3u);
  EXPECT_EQ(v.get("s")->text, "a\xC3\xA9\xF0\x9F\x98\x80");
}

TEST(LiveJson, RefusesWhatIsNotJson) {
  JsonValue v;
  std::string error;
  for (const char* bad :
       {"", "{", "{\"a\":}", "[1,]", "01", "1.", "\"\\x\"", "\"\\ud800\"", "nul", "{} x", "\"a\nb\""})
    EXPECT_FALSE(parse_json(bad, v, error)) << bad;
  EXPECT_FALSE(parse_json(std::string(100, '[') + std::string(100, ']'), v, error));
  EXPECT_NE(error.find("deeply"), std::string::npos);
  std::uint32_t u = 0;
  JsonValue n;
  ASSERT_TRUE(parse_json("1.5", n, error));
  EXPECT_FALSE(as_uint32(&n, u));
  ASSERT_TRUE(parse_json("-1", n, error));
  EXPECT_FALSE(as_uint32(&n, u));
  ASSERT_TRUE(parse_json("4294967295", n, error));
  EXPECT_TRUE(as_uint32(&n, u));
}

TEST(LiveProtocol, BinaryFramesAreLittleEndian) {
  char h[kMessageDataHeader];
  put_message_data_header(0x01020304u, 0x0102030405060708ull, h);
  EXPECT_EQ(std::string(h, 13), std::string("\x01\x04\x03\x02\x01\x08\x07\x06\x05\x04\x03\x02\x01", 13));
  EXPECT_EQ(time_frame(1), std::string("\x02\x01\0\0\0\0\0\0\0", 9));
  const std::string r = service_call_response(1, 2, "json", "{}");
  EXPECT_EQ(r, std::string("\x03\x01\0\0\0\x02\0\0\0\x04\0\0\0json{}", 19));
  ServiceCallRequest req;
  std::string call = r;
  call[0] = 0x02;
  ASSERT_TRUE(parse_service_call_request(call, req));
  EXPECT_EQ(req.service, 1u);
  EXPECT_EQ(req.call, 2u);
  EXPECT_EQ(req.encoding, "json");
  EXPECT_EQ(req.payload, "{}");
  call[9] = 100;  // encoding length past the end
  EXPECT_FALSE(parse_service_call_request(call, req));
  EXPECT_FALSE(parse_service_call_request(call.substr(0, 12), req));
}

TEST(LiveStaticFiles, ServesOnlyFilesOfTheRoot) {
  const std::string dir = ::testing::TempDir() + "live_static_" + std::to_string(::getpid());
  ASSERT_EQ(
      std::system(("rm -rf " + dir + " && mkdir -p " + dir + "/www/sub && echo hi > " + dir +
                   "/www/index.html && echo no > " + dir + "/secret && ln -s ../secret " + dir + "/www/link")
                      .c_str()),
      0);
  const std::string root = dir + "/www";
  EXPECT_EQ(resolve_static(root, "/").status, 200);
  EXPECT_EQ(resolve_static(root, "/index.html?x#y").content_type, "text/html; charset=utf-8");
  EXPECT_EQ(resolve_static(root, "/sub").status, 404);
  EXPECT_EQ(resolve_static(root, "/nothing").status, 404);
  EXPECT_EQ(resolve_static(root, "/link").status, 403);
  for (const char* t : {"/../secret", "/sub/../../secret", "/%2e%2e/secret", "/%2E%2E%2Fsecret",
                        "/%252e%252e/secret", "/..\\secret", "/./index.html"})
    EXPECT_EQ(resolve_static(root, t).status, 403) << t;
  for (const char* t : {"/%", "/%4", "/%zz", "/%00", "index.html"})
    EXPECT_EQ(resolve_static(root, t).status, 400) << t;
  EXPECT_EQ(resolve_static("", "/index.html").status, 404);
}

TEST(LiveClientQueue, HoldsTheLatestPerChannel) {
  ClientQueue q(3);
  std::string error;
  ASSERT_TRUE(q.subscribe(7, 1, error));
  EXPECT_FALSE(q.subscribe(7, 2, error));  // id in use
  EXPECT_FALSE(q.subscribe(8, 1, error));  // channel already subscribed
  EXPECT_FALSE(q.subscribe(8, 3, error));  // no such channel
  ASSERT_TRUE(q.subscribe(8, 0, error));
  q.hold(1, "a");
  q.hold(0, "b");
  q.hold(1, "c");  // replaces "a"
  EXPECT_EQ(q.dropped(), 1u);
  std::vector<std::string> sent;
  q.release([&](std::string_view f) {
    if (!sent.empty()) return false;  // the socket is full after one
    sent.emplace_back(f);
    return true;
  });
  EXPECT_EQ(sent, std::vector<std::string>{"c"});
  EXPECT_TRUE(q.holding(0));
  EXPECT_EQ(q.unsubscribe(8), 0);
  EXPECT_FALSE(q.holding_any());
  EXPECT_EQ(q.unsubscribe(8), -1);
}

TEST(LiveRunControl, PausesStepsAndChangesRate) {
  std::atomic<bool> stop{false};
  RunControl c(1.0, false, &stop);
  double rate = 1.0;
  EXPECT_FALSE(c.before_tick(0, rate).repace);
  c.step(2);
  EXPECT_TRUE(c.before_tick(1, rate).repace);
  EXPECT_TRUE(c.before_tick(2, rate).repace);
  std::string error;
  ASSERT_TRUE(c.set_rate(3.0, error));
  std::thread resumer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    c.resume();
  });
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_TRUE(c.before_tick(3, rate).repace);  // held until resumed
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(90));
  resumer.join();
  EXPECT_EQ(rate, 3.0);
  EXPECT_EQ(c.now_ns(), 3);
  EXPECT_FALSE(c.set_rate(-1, error));
  RunControl wall(1.0, true, &stop);
  EXPECT_FALSE(wall.set_rate(2.0, error));
  c.pause();
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    stop = true;
  });
  c.before_tick(4, rate);  // returns once stopped
  stopper.join();
}

/// A blocking TCP WebSocket client: handshake, one masked text frame, then nothing.
int connect_and_subscribe(std::uint16_t port, const std::string& json, int rcvbuf) {
  const int fd = connect_loopback(port, 0, rcvbuf);
  if (fd < 0 || !ws_upgrade(fd) || !send_all(fd, ws_client_frame(0x1, json))) return -1;
  return fd;
}

TEST(LiveServerTest, AClientThatNeverReadsCostsTheFeedNothing) {
  LiveFeed feed;
  Topic t0{"blob.a", 0, 0, 0, msg_type<Blob>(), nullptr};
  Topic t1{"blob.b", 1, 0, 1, msg_type<Blob>(), nullptr};
  feed.on_subscribe(t0);
  feed.on_subscribe(t1);
  RunControl control(0, false, nullptr);
  LiveOptions o;
  o.port = 0;
  o.client_queue_bytes = 16 << 10;
  LiveServer server(feed, control, topic_edges(GraphSpec{}, feed.topics()), o);
  server.start();
  ASSERT_GT(server.port(), 0);
  const int fd = connect_and_subscribe(
      server.port(), R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1},{"id":2,"channelId":2}]})",
      4096);
  ASSERT_GE(fd, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the subscription lands

  auto slot = msg_type<Blob>()->make_slot(msg_type<Blob>());
  const int n = 20000;  // 80 MB of samples, far more than the socket takes
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    static_cast<Blob*>(slot->data)->v[0] = i;
    slot->stamp_ns = i;
    feed.on_sample(i % 2 ? t1 : t0, *slot);
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::close(fd);
  server.stop();
  // Encoding and copying 4 kB is a few microseconds (more under sanitizers); waiting on the
  // network would be milliseconds.
  EXPECT_LT(s / n, 200e-6) << "a publish took " << s / n * 1e6 << " us";
  EXPECT_GT(server.counts().dropped, static_cast<std::uint64_t>(n / 2))
      << "the slow client's samples were held";
  EXPECT_EQ(server.counts().connections, 1u);
}

}  // namespace
}  // namespace cohort::live
