# `cohort replay` and `cohort rerun` end to end through the binary, on recordings the tests make
# of the example graphs (the way `cohort run --record` makes them).
cohort_library(cohort_replay_fixture SOURCES replay_fixture.cpp
               DEPS cohort_graph cohort_exec cohort_components cohort_record cohort_test_support GTest::gtest)
target_compile_definitions(cohort_replay_fixture PRIVATE COHORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                         COHORT_BINARY_DIR="${PROJECT_BINARY_DIR}")
cohort_test(replay_test SOURCES replay_test.cpp DEPS cohort_replay_fixture LABELS e2e)
add_dependencies(replay_test cohort)
cohort_test(rerun_test SOURCES rerun_test.cpp DEPS cohort_replay_fixture LABELS e2e)
add_dependencies(rerun_test cohort)
cohort_test(replay_graph_test SOURCES replay_graph_test.cpp DEPS cohort_replay_fixture cohort_record LABELS e2e)
add_dependencies(replay_graph_test cohort)
