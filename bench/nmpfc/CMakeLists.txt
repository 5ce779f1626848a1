cohort_bench(nmpfc_bench SOURCES nmpfc_bench.cpp DEPS cohort_nmpfc_algo)
