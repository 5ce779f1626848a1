// What the DDS benchmarks share: the ~100-byte message they send, domains of their own, and a
// second process (this executable started with other arguments) spoken to over pipes.
#pragma once

#include <sys/types.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/core/msg.h"
#include "framework/dds/participant.h"

namespace cohort::bench {

/// 100 bytes on the wire: the encapsulation header, a sequence number and 11 doubles.
struct Payload {
  std::uint64_t seq = 0;
  std::array<double, 11> data{};
  COHORT_MESSAGE("cohort::bench::Payload", seq, data)
};

/// A DDS domain id of this run (1-230), `offset` apart from the others it uses.
unsigned bench_domain(unsigned offset);
/// Loopback options on `domain`.
dds::DdsOptions bench_options(unsigned domain);

/// This executable started with `args` (its main dispatches on args[0]), killed with the
/// benchmark and with its parent; its stdin and stdout are pipes.
class BenchChild {
 public:
  explicit BenchChild(const std::vector<std::string>& args);
  ~BenchChild();
  BenchChild(const BenchChild&) = delete;
  BenchChild& operator=(const BenchChild&) = delete;
  /// Writes `line` and a newline to its stdin and returns the line it answers (empty when it
  /// ended).
  std::string ask(const std::string& line);

 private:
  pid_t pid_ = -1;
  int to_ = -1;    // its stdin
  int from_ = -1;  // its stdout
};

}  // namespace cohort::bench

namespace cohort::bench {

/// `dds_bench --pong DOMAIN SPIN_US`: BM_BridgeRoundTrip's second process (round_trip.cpp).
int run_pong(unsigned domain, std::chrono::nanoseconds spin);
/// `dds_bench --count DOMAIN KIND`: the reader of BM_BridgeThroughput and BM_BurstLoss
/// (flow.cpp), answering "count", "reset" and "matched" on stdin.
int run_counter(unsigned domain, const std::string& kind);

}  // namespace cohort::bench
