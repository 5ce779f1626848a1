// dds_bench: the DDS bridge's benchmarks (round_trip.cpp, flow.cpp). The same executable is
// their second process: `dds_bench --pong DOMAIN SPIN_US` or `dds_bench --count DOMAIN KIND`.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <cstring>

#include "bench/dds/bench_child.h"

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--pong") == 0)
    return cohort::bench::run_pong(static_cast<unsigned>(std::atoi(argv[2])),
                                   std::chrono::microseconds(std::atoi(argv[3])));
  if (argc == 4 && std::strcmp(argv[1], "--count") == 0)
    return cohort::bench::run_counter(static_cast<unsigned>(std::atoi(argv[2])), argv[3]);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
