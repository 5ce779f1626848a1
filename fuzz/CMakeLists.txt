# fuzz/: one entry per reader of outside input (entries.h), their first corpora (seeds.h), and,
# with COHORT_FUZZ (clang, the `fuzz` preset), one libFuzzer target per entry in build-fuzz/fuzz/.
# The entries are built in every build: tests/fuzz runs the kept inputs and the seeds through them.
cohort_library(cohort_fuzz_entries
               SOURCES check.cpp graph_entries.cpp record_entries.cpp mcap_uses.cpp live_entries.cpp live_session.cpp seeds.cpp
               DEPS cohort_graph cohort_exec cohort_record cohort_live cohort_components cohort_report cohort_ws_client)
target_compile_definitions(cohort_fuzz_entries PRIVATE COHORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(COHORT_FUZZ)
  set(COHORT_FUZZ_ENTRIES graph_text graph_overrides mcap_file cdr_message live_input live_session)
  add_executable(fuzz_seeds seeds_main.cpp)
  target_link_libraries(fuzz_seeds PRIVATE cohort_fuzz_entries)
  target_compile_definitions(fuzz_seeds PRIVATE COHORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  cohort_warnings(fuzz_seeds)
  set(targets fuzz_seeds)
  foreach(entry ${COHORT_FUZZ_ENTRIES})
    add_executable(fuzz_${entry} libfuzzer_main.cpp)
    target_compile_definitions(fuzz_${entry} PRIVATE COHORT_FUZZ_ENTRY=${entry})
    target_link_libraries(fuzz_${entry} PRIVATE cohort_fuzz_entries)
    target_link_options(fuzz_${entry} PRIVATE -fsanitize=fuzzer)
    cohort_warnings(fuzz_${entry})
    list(APPEND targets fuzz_${entry})
  endforeach()
  set_target_properties(${targets} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  add_custom_target(fuzz_targets DEPENDS ${targets})
endif()
