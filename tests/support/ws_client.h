// A raw WebSocket client over loopback TCP, for what must reach the live server byte by byte
// (frames it is not meant to like, clients that never read): the tests of the server, its
// benchmark and its fuzz entry. Blocking sockets; each call retries what a signal interrupts.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace cohort::testing {

/// A TCP connection to 127.0.0.1:port with a receive timeout of `timeout_s` [s] (0: none) and,
/// when rcvbuf > 0, that receive buffer [bytes]; -1 when it cannot be made.
int connect_loopback(std::uint16_t port, int timeout_s = 0, int rcvbuf = 0);

/// Writes all of `bytes`; false when the peer closed first.
bool send_all(int fd, std::string_view bytes);

/// Sends a valid foxglove.websocket.v1 upgrade request and reads the reply's head; true when it
/// is "HTTP/1.1 101".
bool ws_upgrade(int fd);

/// A client frame (FIN set) of `opcode` carrying `payload`, masked with a zero key so that the
/// payload goes as it is.
std::string ws_client_frame(std::uint8_t opcode, std::string_view payload);

}  // namespace cohort::testing
