# The DDS bridge's benchmarks. Its own main: the same executable is the second process of each
# benchmark (`dds_bench --pong DOMAIN SPIN_US`, `dds_bench --count DOMAIN KIND`).
add_executable(dds_bench main.cpp bench_child.cpp round_trip.cpp flow.cpp)
target_link_libraries(dds_bench PRIVATE cohort_dds cohort_exec benchmark::benchmark)
set_target_properties(dds_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
cohort_warnings(dds_bench)
