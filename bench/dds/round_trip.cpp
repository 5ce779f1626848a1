// The DDS bridge's round trip against Cyclone's own ddsperf, in the same run.
//
// BM_BridgeRoundTrip: a 100-byte message leaves a port of this process through a DdsWriter (as
// the executor hands a published sample to its sinks), is read by a second cohort process's
// DdsReader into its graph's external channel, returned by a component of that graph through its
// DdsWriter, and read back here into an inlet by a DdsReader (as the executor stages a source's
// samples before a tick). The second process steps its graph when a sample arrives
// (DdsReader::wait, then Executor::tick). Both ends reliable keep-last-1 on loopback, as ddsperf.
//
// ddsperf ping/pong runs for a few seconds as two processes before the benchmark (size 100, the
// same loopback configuration); it prints half the round trip, so ddsperf_rtt_us is twice its
// median. Counters: rtt_us (ours, mean), ddsperf_rtt_us, vs_ddsperf (their ratio).
// BM_BridgeRoundTripSpinning/S: the same with both loop threads spinning S us before they sleep.
//
// `dds_bench --pong DOMAIN SPIN_US` is the second process (started by the benchmark itself).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "bench/dds/bench_child.h"
#include "framework/dds/dds_reader.h"
#include "framework/dds/dds_writer.h"
#include "framework/dds/participant.h"
#include "framework/exec/executor.h"

namespace cohort::bench {
namespace {

/// Returns each new ping on its output (direct feedthrough).
class Relay : public Component {
 public:
  explicit Relay(Builder& b)
      : in_(b.input<Payload>("in", "ping")),
        out_(b.output<Payload>("out", "the ping, returned")),
        last_(b.state<std::uint64_t>("last", 0)) {}
  void step(Context& ctx) const override {
    const Sample<Payload> s = ctx.sample(in_);
    if (!s || s.seq == ctx.state(last_)) return;
    ctx.state(last_) = s.seq;
    ctx.write(out_) = *s.value;
  }

 private:
  InputPort<Payload> in_;
  OutputPort<Payload> out_;
  StateHandle<std::uint64_t> last_;
};

const dds::DdsQos kReliable{true, false, 1};  // ddsperf's ping/pong QoS

/// ddsperf's round trip [us] for 100-byte samples on loopback, twice the median it prints of
/// its per-second medians; 0 when ddsperf cannot be run.
double ddsperf_rtt_us() {
  const std::string config = "/tmp/cohort_dds_bench_" + std::to_string(getpid()) + ".xml";
  std::ofstream(config) << dds::loopback_config();
  const std::string domain = std::to_string(bench_domain(100));
  const std::string cmd = "CYCLONEDDS_URI=file://" + config + " sh -c 'ddsperf -i " + domain +
                          " -D 5 pong >/dev/null 2>&1 & ddsperf -i " + domain +
                          " -D 4 ping size 100; wait' 2>&1";
  FILE* out = popen(cmd.c_str(), "r");
  if (!out) return 0;
  std::vector<double> medians;
  char line[1024];
  while (std::fgets(line, sizeof line, out))
    if (const char* at = std::strstr(line, " 50% ")) medians.push_back(std::atof(at + 5));
  pclose(out);
  std::remove(config.c_str());
  if (medians.empty()) return 0;
  std::sort(medians.begin(), medians.end());
  return 2 * medians[medians.size() / 2];
}

}  // namespace

/// The second process of BM_BridgeRoundTrip: a graph reading ping.out from DDS, relaying it
/// as echo.out; its loop thread spins for `spin` before it sleeps waiting for a ping.
int run_pong(unsigned domain, std::chrono::nanoseconds spin) {
  Registry reg;
  reg.add<Relay>("relay", "returns each new ping");
  GraphSpec g;
  g.clock.step_ns = 1000000;
  g.clock.duration_s = 0;
  g.components.push_back({"echo", "relay", 0, "", {}, {}});
  ExternalSpec ping;
  ping.topic = "ping.out";
  ping.type = msg_type<Payload>();
  g.external.push_back(ping);
  g.external_connections.push_back({"ping", "out", "echo", "in", {}});
  Executor ex(g, reg);
  dds::DdsParticipant p(bench_options(domain));
  dds::DdsWriter writer(p, [](const Topic&) { return kReliable; });
  ex.subscribe(writer, [](const Topic&) { return true; });
  dds::DdsReader reader(p);
  reader.feed(*ex.inlet("ping.out"), kReliable);
  ex.add_source(reader);
  const auto until = std::chrono::steady_clock::now() + std::chrono::minutes(10);
  while (std::chrono::steady_clock::now() < until)
    if (reader.wait(std::chrono::milliseconds(100), spin)) ex.tick();
  return 0;
}

namespace {

/// Round trips with each side's loop thread spinning for `spin_us` before it sleeps.
void round_trips(benchmark::State& state, int spin_us) {
  const double ddsperf_us = ddsperf_rtt_us();
  if (ddsperf_us <= 0) {
    state.SkipWithError("ddsperf (Debian cyclonedds-tools) did not run");
    return;
  }
  const unsigned domain = bench_domain(0);
  const auto spin = std::chrono::microseconds(spin_us);
  BenchChild pong({"--pong", std::to_string(domain), std::to_string(spin_us)});
  dds::DdsParticipant p(bench_options(domain));
  dds::DdsWriter writer(p, [](const Topic&) { return kReliable; });
  TypedSlot<Payload> ping(msg_type<Payload>());
  const Topic topic{"ping.out", 0, 0, 0, msg_type<Payload>(), &ping};
  writer.on_subscribe(topic);
  dds::DdsReader reader(p);
  TypedSlot<Payload> echo(msg_type<Payload>());
  Inlet inlet{"echo.out", &echo};
  reader.feed(inlet, kReliable);

  // One round trip: publish, then stage what arrives until the echo of this ping is there.
  auto round_trip = [&](std::uint64_t seq, std::chrono::milliseconds patience) {
    ping.value.seq = seq;
    ++ping.seq;
    writer.on_sample(topic, ping);
    while (echo.value.seq != seq) {
      if (!reader.wait(patience, spin)) return false;
      reader.advance_to(0);
    }
    return true;
  };
  std::uint64_t seq = 0;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!round_trip(++seq, std::chrono::milliseconds(100)))  // until both sides have matched
    if (std::chrono::steady_clock::now() > give_up) {
      state.SkipWithError("the pong process never answered");
      return;
    }
  for (int i = 0; i < 1000; ++i) round_trip(++seq, std::chrono::seconds(1));  // warm up

  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state)
    if (!round_trip(++seq, std::chrono::seconds(1))) {
      state.SkipWithError("an echo was lost");
      return;
    }
  const double rtt_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
      static_cast<double>(state.iterations());
  state.counters["rtt_us"] = rtt_us;
  state.counters["ddsperf_rtt_us"] = ddsperf_us;
  state.counters["vs_ddsperf"] = rtt_us / ddsperf_us;
}
void BM_BridgeRoundTrip(benchmark::State& state) {
  round_trips(state, 0);  // as cohort waits: asleep until Cyclone's thread wakes it
}
BENCHMARK(BM_BridgeRoundTrip)->UseRealTime()->Unit(benchmark::kMicrosecond);

// Argument: how long each side's loop thread spins before it sleeps waiting for a sample [us]
// (DdsReader::wait's `spin`). A spin shorter than the round trip only burns the time the other
// threads need; a longer one saves the two wake-ups when a core is free to spin on, and costs
// more than it saves when the machine is busy.
void BM_BridgeRoundTripSpinning(benchmark::State& state) {
  round_trips(state, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_BridgeRoundTripSpinning)->Arg(100)->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace cohort::bench
