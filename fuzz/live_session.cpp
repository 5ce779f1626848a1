// The live server as a client reaches it: one LiveServer runs on a loopback port for the whole
// fuzz process, and each input is what one TCP client sends it.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <memory>
#include <string>

#include "components/msgs/robot.h"
#include "components/msgs/target.h"
#include "framework/core/msg_type.h"
#include "framework/live/live_server.h"
#include "fuzz/entries.h"

namespace cohort::fuzz {
namespace {

const char* const kHandshake =
    "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
    "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
    "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n";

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
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  check(fd >= 0, "no socket");
  timeval tv{5, 0};  // an answer the server never finishes is a hang
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  // A connect that a signal interrupts goes on in the background: asked again, it says so.
  int r = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  while (r != 0 && (errno == EINTR || errno == EALREADY))
    r = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  check(r == 0 || errno == EISCONN, "the live server stopped accepting");
  return fd;
}

bool send_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;  // libFuzzer's timer signal
    if (w <= 0) return false;               // the server closed first: it may, for a bad request
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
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

bool upgrade(int fd) {
  if (!send_all(fd, kHandshake, std::char_traits<char>::length(kHandshake))) return false;
  std::string reply;
  char c;
  while (reply.find("\r\n\r\n") == std::string::npos) {
    const ssize_t r = ::recv(fd, &c, 1, 0);
    if (r < 0 && errno == EINTR) continue;
    if (r != 1) break;
    reply += c;
  }
  check(reply.rfind("HTTP/1.1 101", 0) == 0, "the live server refused a valid WebSocket handshake");
  return true;
}

}  // namespace

void live_session(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const int fd = connect_to(server().server->port());
  const bool frames = data[0] % 2 == 0;  // else the bytes are the whole request, HTTP or not
  if (!frames || upgrade(fd)) {
    if (send_all(fd, reinterpret_cast<const char*>(data + 1), size - 1)) ::shutdown(fd, SHUT_WR);
    check(read_to_close(fd), "the live server kept a connection open after its client ended it");
  }
  ::close(fd);
}

}  // namespace cohort::fuzz
