# Shared settings for cohort's own targets.

if(COHORT_FUZZ)  # every target instrumented for coverage; the fuzz targets link libFuzzer's main
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(COHORT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings as errors on our own code only (outside headers are included as SYSTEM by CMake).
function(cohort_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wno-missing-field-initializers)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")  # the fuzz build
    # Clang reports `this` unused in a generic lambda instantiated for a message without fields;
    # the GCC-only warnings turned off for GCC's false reports are unknown to it.
    target_compile_options(${target} PRIVATE -Wno-unused-lambda-capture -Wno-unknown-warning-option)
  endif()
endfunction()

# cohort_library(NAME SOURCES... [DEPS ...] [PRIVATE_DEPS ...])
# Every include is rooted at the repository top ("framework/core/context.h"); which folder may
# include which is enforced by the target dependencies below and by tests/layering_check.sh.
function(cohort_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(${name} STATIC ${ARG_SOURCES})
    target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
    target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    cohort_warnings(${name})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

# cohort_test(NAME SOURCES... [DEPS ...] [LABELS ...] [SERIAL]): a GoogleTest executable in CTest;
# SERIAL runs its tests alone (wall-clock runs whose outcome depends on having the cores).
function(cohort_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE COHORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             COHORT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  cohort_warnings(${name})
  # GCC 12 reports false stringop-overflow errors in std::vector initializer lists at -O2/-O3
  # (GCC bug 107138); test tables are full of those.
  # and, at -O1 with sanitizers, false maybe-uninitialized errors inside std::regex's std::function.
  target_compile_options(${name} PRIVATE -Wno-stringop-overflow -Wno-maybe-uninitialized)
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  # gtest_discover_tests (CMake 3.25) splits a list value of PROPERTIES into separate words, so the
  # second label would become a property name. Several labels are joined into one word instead
  # ("integration-no-sanitize"): ctest -L/-LE take regular expressions, so `-LE no-sanitize` and
  # `-L integration` still select it.
  string(JOIN "-" labels ${ARG_LABELS})
  set(serial FALSE)
  if(ARG_SERIAL)
    set(serial TRUE)
  endif()
  # Scratch files (::testing::TempDir(), tests/support scratch_path) go into the build tree, which a
  # clean build removes, instead of piling up in /tmp run after run.
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/test-tmp)
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" RUN_SERIAL ${serial} ENVIRONMENT
                       "TEST_TMPDIR=${PROJECT_BINARY_DIR}/test-tmp/" DISCOVERY_TIMEOUT 60)
endfunction()

# cohort_bench(NAME SOURCES... [DEPS ...]): a Google Benchmark executable in build/bench/.
function(cohort_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  cohort_warnings(${name})
endfunction()
