# Recording throughput (build/bench/record_bench).
cohort_bench(record_bench SOURCES record_bench.cpp DEPS cohort_record)
