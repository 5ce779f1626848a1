// The fuzz entries: one function per reader of outside input, each taking one input of any bytes.
// libfuzzer_main.cpp makes each a libFuzzer target (`make fuzz`); tests/fuzz runs every input kept
// under fuzz/regressions/<entry>/ through the same function in the normal test suites, so a bug
// once found stays fixed without clang.
//
// An entry returns normally for every input. It aborts (through check()) only when a property
// that holds for every input breaks: a diagnostic without its file, a message that decodes but
// does not survive re-encoding, a static file served from outside its directory.
#pragma once

#include <cstddef>
#include <cstdint>

namespace cohort::fuzz {

/// A graph file's text, loaded as graphs/fuzz.yaml (so that includes of the shipped graphs
/// resolve) and, when it loads, built into an executor.
void graph_text(const std::uint8_t* data, std::size_t size);
/// Up to four `--set` lines (one per line of the input) applied to graphs/paper/sim1_convergence.yaml.
void graph_overrides(const std::uint8_t* data, std::size_t size);
/// An MCAP file: opened (summary or recovery scan), verified, every message read in time order
/// and decoded when its schema is a cohort message type, its formation metrics computed, exported
/// as CSV and replayed into a graph (mcap_uses.h).
void mcap_file(const std::uint8_t* data, std::size_t size);
/// CDR bytes of a message type chosen by the first byte: decoded; a message that decodes must
/// encode to bytes that decode to an equal message.
void cdr_message(const std::uint8_t* data, std::size_t size);
/// What a live client sends, by the first byte: a text frame (JSON: subscribe, unsubscribe), a
/// binary frame (service call request and its JSON arguments) or an HTTP request target (must
/// never resolve outside the page's directory).
void live_input(const std::uint8_t* data, std::size_t size);

/// What one TCP client sends a running live server, by the first byte: after a valid WebSocket
/// handshake, the rest as frames (even), or the rest as the whole request (odd). The server must
/// go on accepting, and close every connection its client has ended.
void live_session(const std::uint8_t* data, std::size_t size);

/// Aborts with `what` on stderr unless `ok`: a property of the entry broke.
void check(bool ok, const char* what);

}  // namespace cohort::fuzz
