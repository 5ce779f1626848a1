# What several benchmarks share: the registry of every component and the paper's graphs.
cohort_library(cohort_bench_support SOURCES paper_graphs.cpp DEPS cohort_graph cohort_components)
target_compile_definitions(cohort_bench_support PRIVATE COHORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
