# The live server's cost to a run (build/bench/live_bench): Sim 1 as fast as possible with and
# without --live and two clients subscribed to every channel.
cohort_bench(live_bench SOURCES live_bench.cpp DEPS cohort_graph cohort_exec cohort_live cohort_components cohort_bench_support cohort_ws_client)
