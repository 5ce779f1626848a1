// The live server as a client reaches it: one LiveServer runs on a loopback port for the whole
// fuzz process, and each input is what one TCP client sends it.
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "components/msgs/robot.h"
#include "components/msgs/target.h"
#include "framework/core/msg_type.h"
#include "framework/live/live_server.h"
#include "fuzz/entries.h"
#include "tests/support/ws_client.h"

namespace cohort::fuzz {
namespace {

/// A server as `cohort replay --live` runs one: two channels, the graph channel, and every
/// service, seek included. Nothing ticks: the run control only takes the requests.
struct Server {
  live::LiveFeed feed;
  live::RunControl control{1.0, false, nullptr};
  std::unique_ptr<live::LiveServer> server;

  Server() {
    feed.on_subscribe(Topic{"plant.states", 0, 0, 0, msg_type<msgs::TeamStates>(), nullptr});
    feed.on_subscribe(Topic{"vision_1.observation", 1, 1, 0, msg_type<msgs::Observation>(), nullptr});
    control.allow_seek(0, 10'000'000'000);
    live::LiveOptions o;
    o.port = 0;
    o.static_dir = std::filesystem::weakly_canonical(COHORT_SOURCE_DIR "/web").string();
    o.max_text_bytes = 4096;
    o.max_frame_bytes = 8192;
    server =
        std::make_unique<live::LiveServer>(feed, control, live::topic_edges(GraphSpec{}, feed.topics()), o);
    server->serve_graph(
        R"({"type":"object"})", [] {},
        [](const std::vector<std::uint64_t>&) { return std::string(R"({"components":[]})"); });
    server->start();
  }
};

Server& server() {
  static Server s;
  return s;
}

int connect_to(std::uint16_t port) {
  const int fd = testing::connect_loopback(port, 5);  // an answer the server never finishes is a hang
  check(fd >= 0, "the live server stopped accepting");
  return fd;
}

/// Reads what the server sends until it closes the connection; false when it still has not
/// after the receive timeout.
bool read_to_close(int fd) {
  char buf[4096];
  for (;;) {
    const ssize_t r = ::recv(fd, buf, sizeof buf, 0);
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) return true;
    if (r < 0) return errno != EAGAIN && errno != EWOULDBLOCK;  // reset: closed too
  }
}

}  // namespace

void live_session(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const int fd = connect_to(server().server->port());
  if (data[0] % 2 == 0)  // frames after a valid handshake; else the bytes are the whole request
    check(testing::ws_upgrade(fd), "the live server refused a valid WebSocket handshake");
  if (testing::send_all(fd, std::string_view(reinterpret_cast<const char*>(data + 1), size - 1)))
    ::shutdown(fd, SHUT_WR);
  check(read_to_close(fd), "the live server kept a connection open after its client ended it");
  ::close(fd);
}

}  // namespace cohort::fuzz
