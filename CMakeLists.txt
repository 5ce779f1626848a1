cmake_minimum_required(VERSION 3.22)
project(cohort VERSION 0.1.0 DESCRIPTION "Component framework for multi-robot formation control"
        LANGUAGES C CXX)

# C++17: Simbody 3.7 and websocketpp headers do not compile as C++20 with GCC 12.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(COHORT_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(COHORT_BENCH "Build the benchmarks" ON)
option(COHORT_MINIMAL "Build only the framework and the basic components (for framework work)" OFF)
option(COHORT_FUZZ "Instrument for libFuzzer (clang) and build the fuzz targets (fuzz/)" OFF)

include(cmake/cohort.cmake)
include(cmake/cohort_abi.cmake)

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(GTest REQUIRED)
if(COHORT_BENCH)
  find_package(benchmark REQUIRED)
endif()

enable_testing()

add_subdirectory(framework)
# Its own binary folder: ${CMAKE_BINARY_DIR}/web is the built page, served as it is.
add_subdirectory(web ${CMAKE_BINARY_DIR}/web-build)
add_subdirectory(components)
add_subdirectory(tools)
if(NOT COHORT_MINIMAL)
  add_subdirectory(fuzz)
endif()
add_subdirectory(tests)
if(COHORT_BENCH)
  add_subdirectory(bench)
endif()
include(cmake/cohort_install.cmake)
