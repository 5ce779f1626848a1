// Recording throughput: the background Recorder (lz4 chunks, to a file) against writing the
// same message bytes with plain write() calls, in the same run. Budget: >= 2 M messages/s.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

#include "framework/core/msg_type.h"
#include "framework/record/mcap_writer.h"
#include "framework/record/recorder.h"

namespace {

/// A 100-byte message (in CDR: 4-byte header, id, padding, 11 doubles).
struct Sample {
  std::int32_t id = 0;
  std::array<double, 11> values{};
  COHORT_MESSAGE("cohort::bench::Sample", id, values)
};

constexpr int kMessages = 1'000'000;  // per benchmark iteration
constexpr int kPool = 1024;           // distinct messages, cycled (realistic for lz4)

const std::vector<Sample>& pool() {
  static const std::vector<Sample> p = [] {
    std::vector<Sample> v(kPool);
    for (int i = 0; i < kPool; ++i) {
      v[i].id = i % 7;
      for (int k = 0; k < 11; ++k) v[i].values[k] = 0.001 * i * (k + 1) - 0.5 * k;
    }
    return v;
  }();
  return p;
}

// CPU time of the whole process, every thread [s]: with other work on the machine, wall-clock
// rates vary, this does much less.
double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// CPU time of the calling thread [s]: what push() costs the control loop.
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string bench_path(const char* name) {
  return (std::filesystem::temp_directory_path() /
          (std::string("cohort_record_bench_") + std::to_string(::getpid()) + "_" + name))
      .string();
}

void BM_RecorderThroughput(benchmark::State& state) {
  using namespace cohort::record;
  const auto& msgs = pool();
  const std::string path = bench_path("recorder.mcap");
  std::uint64_t bytes = 0, dropped = 0, retries = 0;
  double cpu = 0, caller_cpu = 0;
  for (auto _ : state) {
    // Starting a recording (file, queue, threads) is not part of its throughput.
    state.PauseTiming();
    RecorderOptions o;
    o.writer.compression = Compression::Lz4;
    o.encode_in = state.range(0) == 0 ? EncodeIn::Writer : EncodeIn::Caller;
    o.writer.compression_threads = static_cast<int>(state.range(1));
    auto rec = std::make_unique<Recorder>(path, o);
    const auto a = rec->add_channel("/robot1/state", cohort::msg_type<Sample>());
    const auto b = rec->add_channel("/robot2/state", cohort::msg_type<Sample>());
    state.ResumeTiming();
    const double cpu0 = process_cpu_s();
    const double caller0 = thread_cpu_s();
    for (int i = 0; i < kMessages; ++i) {
      // Count every message: when the queue is full, wait a little and retry, so nothing is
      // dropped and the measured rate is what the writer sustains.
      while (!rec->try_push(i & 1 ? b : a, 1000ll * i, &msgs[i % kPool])) {
        ++retries;
        std::this_thread::sleep_for(std::chrono::microseconds(20));
      }
    }
    caller_cpu += thread_cpu_s() - caller0;
    const RecordSummary s = rec->finish();
    cpu += process_cpu_s() - cpu0;
    bytes = s.bytes;
    dropped += s.dropped;
  }
  state.SetItemsProcessed(state.iterations() * kMessages);
  state.counters["file_MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["dropped"] = static_cast<double>(dropped);
  state.counters["full_queue_retries"] = static_cast<double>(retries);
  state.counters["cpu_ns_per_msg"] = 1e9 * cpu / static_cast<double>(state.iterations() * kMessages);
  state.counters["push_cpu_ns"] = 1e9 * caller_cpu / static_cast<double>(state.iterations() * kMessages);
  std::filesystem::remove(path);
}
BENCHMARK(BM_RecorderThroughput)
    ->ArgNames({"encode_in_caller", "compression_threads"})
    ->Args({0, 2})
    ->Args({1, 2})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

void BM_McapWriter(benchmark::State& state) {
  // The writer alone on the calling thread: encoding, chunking, lz4 and write().
  using namespace cohort::record;
  const auto& msgs = pool();
  const std::string path = bench_path("writer.mcap");
  std::vector<std::uint8_t> cdr;
  for (auto _ : state) {
    WriterOptions o;
    o.compression = Compression::Lz4;
    McapWriter w(path, o);
    const auto a = w.add_channel("/robot1/state", cohort::msg_type<Sample>());
    for (int i = 0; i < kMessages; ++i) {
      cdr.clear();
      cohort::encode_cdr(msgs[i % kPool], cdr);
      w.write(a, 1000ull * i, 1000ull * i, cdr.data(), cdr.size());
    }
    w.finish();
  }
  state.SetItemsProcessed(state.iterations() * kMessages);
  std::filesystem::remove(path);
}
BENCHMARK(BM_McapWriter)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

void BM_PlainWrite(benchmark::State& state) {
  // The same message bytes (already encoded) copied into a 1 MiB buffer and written with
  // write(): the floor any recorder is measured against.
  const auto& msgs = pool();
  std::vector<std::vector<std::uint8_t>> encoded(kPool);
  for (int i = 0; i < kPool; ++i) cohort::encode_cdr(msgs[i], encoded[i]);
  const std::string path = bench_path("plain.bin");
  std::vector<std::uint8_t> buf(1u << 20);
  std::uint64_t bytes = 0;
  double cpu = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    state.ResumeTiming();
    if (fd < 0) {
      state.SkipWithError("cannot create the output file");
      return;
    }
    const double cpu0 = process_cpu_s();
    std::size_t used = 0;
    bytes = 0;
    auto flush = [&] {
      for (std::size_t off = 0; off < used;) {
        const ssize_t w = ::write(fd, buf.data() + off, used - off);
        if (w <= 0) return false;
        off += static_cast<std::size_t>(w);
      }
      bytes += used;
      used = 0;
      return true;
    };
    bool ok = true;
    for (int i = 0; i < kMessages && ok; ++i) {
      const auto& m = encoded[i % kPool];
      if (used + m.size() > buf.size()) ok = flush();
      std::memcpy(buf.data() + used, m.data(), m.size());
      used += m.size();
    }
    ok = ok && flush();
    cpu += process_cpu_s() - cpu0;
    ::close(fd);
    if (!ok) state.SkipWithError("write failed");
  }
  state.SetItemsProcessed(state.iterations() * kMessages);
  state.counters["file_MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["cpu_ns_per_msg"] = 1e9 * cpu / static_cast<double>(state.iterations() * kMessages);
  std::filesystem::remove(path);
}
BENCHMARK(BM_PlainWrite)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
