# Helpers shared by the end-to-end tests of several folders (running the binary, scratch files).
cohort_library(cohort_test_support SOURCES cli_run.cpp DEPS GTest::gtest)
# No gtest: the fuzz entries and the benchmarks use it too.
cohort_library(cohort_ws_client SOURCES ws_client.cpp)
target_compile_definitions(cohort_test_support PRIVATE COHORT_BINARY_DIR="${PROJECT_BINARY_DIR}")
if(NOT COHORT_MINIMAL)  # needs the robotics components
  cohort_library(cohort_test_graph_run SOURCES graph_run.cpp
                 DEPS cohort_graph cohort_exec cohort_components cohort_metrics cohort_msgs GTest::gtest)
  target_compile_definitions(cohort_test_graph_run PRIVATE COHORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
