cohort_bench(framework_bench SOURCES framework_bench.cpp DEPS cohort_exec cohort_msgs)
