# A component library kept in its own repository, built against an installed cohort:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<cohort prefix> && cmake --build build
#   ctest --test-dir build
#   COHORT_PLUGIN_PATH=$PWD/build <cohort prefix>/bin/cohort run graphs/kicked_ball.yaml
cmake_minimum_required(VERSION 3.22)
project(ball_monitor LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(cohort REQUIRED)
find_package(GTest REQUIRED)

# libball_monitor.so: what `cohort` loads (the graph names it `ball_monitor`).
cohort_add_component_library(ball_monitor SOURCES src/ball_speed.cpp src/plugin.cpp)
target_compile_options(ball_monitor PRIVATE -Wall -Wextra -Werror)

# The unit test links the component's code with the framework's (the Harness), no `cohort` binary.
enable_testing()
add_executable(ball_speed_test test/ball_speed_test.cpp src/ball_speed.cpp)
target_include_directories(ball_speed_test PRIVATE src)
target_link_libraries(ball_speed_test PRIVATE cohort::testing cohort::msgs GTest::gtest_main)
target_compile_options(ball_speed_test PRIVATE -Wall -Wextra -Werror)
include(GoogleTest)
gtest_discover_tests(ball_speed_test)
