# Helpers shared by the end-to-end tests of several folders (running the binary, scratch files).
cohort_library(cohort_test_support SOURCES cli_run.cpp DEPS GTest::gtest)
target_compile_definitions(cohort_test_support PRIVATE COHORT_BINARY_DIR="${PROJECT_BINARY_DIR}")
