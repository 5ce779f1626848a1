# Closed-loop runs of the target-loss scenarios (graphs/target_loss/, graphs/demo.yaml) and of the
# paper's Sim 3 with every real component. They take a few seconds in a release build and minutes
# under the sanitizers, so only the leader-lost run is kept in the sanitizer suite.
cohort_library(cohort_target_loss_run SOURCES target_loss_run.cpp scenario_checks.cpp
               DEPS cohort_test_graph_run cohort_metrics cohort_graph cohort_exec cohort_components cohort_msgs cohort_leader_planner_algo
                    GTest::gtest)
target_compile_definitions(cohort_target_loss_run PRIVATE COHORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Two labels: cohort_test hands LABELS to gtest_discover_tests, whose generated script splits a
# list of labels into separate arguments (only the first survives), so this executable is
# declared by hand (otherwise as cohort_test does) and runs as one CTest test.
add_executable(target_loss_test target_loss_test.cpp)
target_link_libraries(target_loss_test PRIVATE cohort_target_loss_run GTest::gtest_main)
target_compile_definitions(target_loss_test PRIVATE COHORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    COHORT_BINARY_DIR="${PROJECT_BINARY_DIR}")
cohort_warnings(target_loss_test)
target_compile_options(target_loss_test PRIVATE -Wno-stringop-overflow)
add_test(NAME target_loss_scenarios COMMAND target_loss_test)
set_tests_properties(target_loss_scenarios PROPERTIES LABELS "integration;no-sanitize" TIMEOUT 300)
cohort_test(leader_lost_test SOURCES leader_lost_test.cpp DEPS cohort_target_loss_run LABELS integration)
