// live_bench: what the live server costs a run. Simulation 1 (graphs/paper/sim1_convergence.yaml,
// its full 20 s) as fast as possible (rate 0), alone and with the live session as `cohort run
// --live` wires it (its feed subscribed to every topic, its gate consulted every tick, the live
// graph's snapshots of counts, steps and warnings) and two WebSocket clients subscribed to every
// channel, /cohort/graph included, each reading everything on a thread of its own (plain
// sockets: the handshake, one subscribe, then read until closed).
//
// BM_Sim1/0 is the plain run, BM_Sim1/1 the live one. After them it prints the slowdown from
// runs that alternate between the two (medians of seven pairs) against its budget, at most 5%
// slower; with --live_bench_check it exits 1 when the budget is missed. It also prints the CPU
// time of the loop's thread alone, which other load on the machine changes less than wall time:
// on a machine whose cores are all busy, the server's and the clients' threads take wall time
// from the loop that they do not take on an idle one.
#include <benchmark/benchmark.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bench/support/paper_graphs.h"
#include "framework/exec/executor.h"
#include "framework/graph/loader.h"
#include "framework/live/executor_feed.h"
#include "framework/live/live_session.h"
#include "tests/support/ws_client.h"

namespace {

using namespace cohort;

using bench::median;
using bench::registry;
using bench::sim1;

/// A client that subscribes to channels 1..n and reads everything until the server closes.
class ReadingClient {
 public:
  ReadingClient(std::uint16_t port, std::size_t channels) {
    fd_ = testing::connect_loopback(port);
    if (fd_ < 0) throw std::runtime_error("connect");
    if (!testing::ws_upgrade(fd_)) throw std::runtime_error("WebSocket upgrade refused");
    std::string json = R"({"op":"subscribe","subscriptions":[)";
    for (std::size_t k = 1; k <= channels; ++k)
      json += (k > 1 ? "," : "") + std::string(R"({"id":)") + std::to_string(k) + R"(,"channelId":)" +
              std::to_string(k) + "}";
    json += "]}";
    if (!testing::send_all(fd_, testing::ws_client_frame(0x1, json))) throw std::runtime_error("write");
    reader_ = std::thread([this] {
      std::vector<char> buf(1 << 16);
      for (ssize_t n; (n = ::read(fd_, buf.data(), buf.size())) > 0;) bytes_ += static_cast<std::size_t>(n);
    });
  }
  ~ReadingClient() {
    ::shutdown(fd_, SHUT_RDWR);
    reader_.join();
    ::close(fd_);
  }
  std::size_t bytes() const { return bytes_.load(); }

 private:
  int fd_ = -1;
  std::thread reader_;
  std::atomic<std::size_t> bytes_{0};
};

struct Timing {
  double wall = 0;        // [s] of the run loop
  double cpu = 0;         // [s] of the loop's thread during the run loop
  std::size_t bytes = 0;  // received by the first client
};

double thread_cpu_s() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

/// One full Sim 1 run at rate 0, with or without the live server and two clients [s].
Timing run_once(bool live) {
  Executor ex(sim1(), registry());
  RunOptions ro;
  ro.rate = 0;
  std::unique_ptr<live::LiveSession> session;
  std::vector<std::unique_ptr<ReadingClient>> clients;
  if (live) {
    live::SessionOptions so;
    so.server.port = 0;
    so.step_ns = ex.step_ns();
    session = std::make_unique<live::LiveSession>(so);
    live::serve_executor(*session, ex, registry());  // as cohort run --live
    session->start();
    for (int i = 0; i < 2; ++i)
      clients.push_back(std::make_unique<ReadingClient>(session->port(), ex.topics().size() + 1));
    while (session->counts().connections < 2) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the subscriptions land
    ro.gate = live::session_gate(*session, ex);
  }
  const double cpu0 = thread_cpu_s();
  const RunResult r = ex.run(ro);
  Timing t{r.wall_s, thread_cpu_s() - cpu0, 0};
  if (live) {
    session->finish();
    t.bytes = clients[0]->bytes();
  }
  return t;
}

void BM_Sim1(benchmark::State& state) {
  const bool live = state.range(0) != 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    const Timing t = run_once(live);
    state.SetIterationTime(t.wall);
    bytes = t.bytes;
  }
  state.counters["client_MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_Sim1)->Arg(0)->Arg(1)->UseManualTime()->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  const bool check = bench::take_flag(argc, argv, "--live_bench_check");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();  // --benchmark_filter=NONE: only the budget below
  benchmark::Shutdown();
  // Alternating runs, so that both see the same load of a shared machine; medians of 7 pairs.
  std::vector<double> plain, live, plain_cpu, live_cpu;
  std::size_t bytes = 0;
  for (int k = 0; k < 7; ++k) {
    const Timing p = run_once(false);
    plain.push_back(p.wall);
    plain_cpu.push_back(p.cpu);
    const Timing t = run_once(true);
    live.push_back(t.wall);
    live_cpu.push_back(t.cpu);
    bytes = t.bytes;
  }
  const double ratio = median(live) / median(plain);
  const bool ok = ratio <= 1.05;
  std::printf(
      "\nlive_bench (alternating runs, medians of 7): Sim 1 at rate 0 plain %.3f s, with --live and two "
      "clients %.3f s (each client read %.1f MB)\n",
      median(plain), median(live), static_cast<double>(bytes) / 1e6);
  std::printf("live_bench: the loop's thread alone: %.3f s CPU plain, %.3f s live (x%.3f)\n",
              median(plain_cpu), median(live_cpu), median(live_cpu) / median(plain_cpu));
  std::printf("live_bench: budget <= 5%% slower: %s (x%.3f, %+.1f%%)\n", ok ? "met" : "MISSED", ratio,
              100 * (ratio - 1));
  return check && !ok ? 1 : 0;
}
