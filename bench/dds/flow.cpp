// Messages through the DDS bridge one way, writer in this process, reader in a second one
// (`dds_bench --count`), both cohort's: a DdsWriter as the executor drives it (on_sample:
// encode, dds_write) and a DdsTap that decodes every sample (what `cohort record` reads with).
//
// BM_BridgeThroughput: bursts of 20000 ~100-byte messages, reliable with a history of 1024 so
// that Cyclone's flow control paces the writer and nothing is lost; time from the first write
// to the last sample received. Counters: msgs_per_s, lost.
// BM_BurstLoss/KIND/N: N messages as fast as the writer goes, with cohort's QoS of a kind of
// delivery (0 state: best effort keep last 1; 1 reliable_state: reliable keep last 1; 3 event:
// reliable transient-local keep last 16), counted at the reader. Counters: received, lost,
// loss_pct (of N), msgs_per_s (received over the time to the last one).
#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>

#include "bench/dds/bench_child.h"
#include "framework/core/delivery.h"
#include "framework/dds/dds_tap.h"
#include "framework/dds/dds_writer.h"
#include "framework/dds/participant.h"

namespace cohort::bench {
namespace {

constexpr const char* kTopic = "cohort/burst/out";
const dds::DdsQos kStream{true, false, 1024};  // reliable, deep enough for flow control

dds::DdsQos qos_of(const std::string& kind) {
  if (kind == "stream") return kStream;
  return dds::dds_qos(parse_delivery(kind).value_or(Delivery::State));
}

/// The writing side: a DdsWriter on burst.out and the counting process.
struct Flow {
  dds::DdsParticipant participant;
  dds::DdsQos qos;
  dds::DdsWriter writer;
  TypedSlot<Payload> slot{msg_type<Payload>()};
  Topic topic{"burst.out", 0, 0, 0, msg_type<Payload>(), &slot};
  BenchChild counter;

  Flow(unsigned domain, const std::string& kind)
      : participant(bench_options(domain)),
        qos(qos_of(kind)),
        writer(participant, [this](const Topic&) { return qos; }),
        counter({"--count", std::to_string(domain), kind}) {
    writer.on_subscribe(topic);
  }
  bool matched() {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < until) {
      if (counter.ask("matched") == "1" && writer.stats().at(0).matched == 1) {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  /// Writes n messages as fast as it can; returns how many arrived and the time from the first
  /// write to the last arrival [s] (the count unchanged for `settle` ends the wait).
  std::pair<std::uint64_t, double> burst(std::uint64_t n, std::chrono::milliseconds settle) {
    counter.ask("reset");
    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint64_t i = 0; i < n; ++i) {
      slot.value.seq = i;
      ++slot.seq;
      writer.on_sample(topic, slot);
    }
    std::uint64_t got = 0;
    auto last = std::chrono::steady_clock::now();
    while (got < n && std::chrono::steady_clock::now() - last < settle) {
      const std::uint64_t now_got = std::stoull("0" + counter.ask("count"));
      if (now_got != got) {
        got = now_got;
        last = std::chrono::steady_clock::now();
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    return {got, std::chrono::duration<double>(last - t0).count()};
  }
};

void run_bursts(benchmark::State& state, Flow& flow, std::uint64_t n) {
  if (!flow.matched()) {
    state.SkipWithError("the counting process never matched");
    return;
  }
  flow.burst(n, std::chrono::milliseconds(200));  // warm up
  std::uint64_t sent = 0, received = 0;
  double seconds = 0;
  for (auto _ : state) {
    const auto [got, s] = flow.burst(n, std::chrono::milliseconds(200));
    state.SetIterationTime(s);
    sent += n;
    received += got;
    seconds += s;
  }
  const double bursts = static_cast<double>(state.iterations());
  state.counters["received"] = static_cast<double>(received) / bursts;
  state.counters["lost"] = static_cast<double>(sent - received) / bursts;
  state.counters["loss_pct"] = 100.0 * static_cast<double>(sent - received) / static_cast<double>(sent);
  state.counters["msgs_per_s"] = seconds > 0 ? static_cast<double>(received) / seconds : 0;
}

void BM_BridgeThroughput(benchmark::State& state) {
  Flow flow(bench_domain(20), "stream");
  run_bursts(state, flow, 20000);
}
BENCHMARK(BM_BridgeThroughput)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_BurstLoss(benchmark::State& state) {
  const auto kind = static_cast<Delivery>(state.range(0));
  Flow flow(bench_domain(30 + static_cast<unsigned>(state.range(0))), delivery_name(kind));
  state.SetLabel(delivery_name(kind));
  run_bursts(state, flow, static_cast<std::uint64_t>(state.range(1)));
}
BENCHMARK(BM_BurstLoss)
    ->ArgsProduct({{static_cast<int>(Delivery::State), static_cast<int>(Delivery::ReliableState),
                    static_cast<int>(Delivery::Event)},
                   {1000, 10000}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

}  // namespace

int run_counter(unsigned domain, const std::string& kind) {
  dds::DdsParticipant p(bench_options(domain));
  dds::Wakeup wakeup;
  dds::DdsTap tap(p, kTopic, *msg_type<Payload>(), qos_of(kind), wakeup);
  std::atomic<std::uint64_t> count{0};
  std::atomic<bool> stop{false};
  std::thread drainer([&] {
    while (!stop.load()) {
      wakeup.wait(std::chrono::milliseconds(10));
      wakeup.clear();
      tap.drain([&](const void*, std::int64_t) { count.fetch_add(1); });
    }
  });
  for (std::string line; std::getline(std::cin, line);) {
    if (line == "reset") count.store(0);
    const std::uint64_t answer = line == "matched" ? tap.stats().matched_writers : count.load();
    std::printf("%llu\n", static_cast<unsigned long long>(answer));
    std::fflush(stdout);
  }
  stop.store(true);
  drainer.join();
  return 0;
}

}  // namespace cohort::bench
