# The closed-loop Sim 1 graph against the plant alone (build/bench/world_bench).
cohort_bench(world_bench SOURCES world_bench.cpp DEPS cohort_graph cohort_exec cohort_components cohort_bench_support)
