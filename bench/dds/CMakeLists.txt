# The DDS bridge against ddsperf. Its own main: `dds_bench --pong DOMAIN` is the second process
# of BM_BridgeRoundTrip.
add_executable(dds_bench dds_bench.cpp)
target_link_libraries(dds_bench PRIVATE cohort_dds cohort_exec benchmark::benchmark)
set_target_properties(dds_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
cohort_warnings(dds_bench)
