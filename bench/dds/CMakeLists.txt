# The DDS bridge's benchmarks, and what lockstep costs a split Sim 1 (lockstep_bench.cpp, which
# runs the cohort binary). Its own main: the same executable is the second process of each bridge
# benchmark (`dds_bench --pong DOMAIN SPIN_US`, `dds_bench --count DOMAIN KIND`).
add_executable(dds_bench main.cpp bench_child.cpp round_trip.cpp flow.cpp lockstep_bench.cpp)
target_compile_definitions(dds_bench PRIVATE COHORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             COHORT_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(dds_bench cohort)
target_link_libraries(dds_bench PRIVATE cohort_dds cohort_exec benchmark::benchmark)
set_target_properties(dds_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
cohort_warnings(dds_bench)
