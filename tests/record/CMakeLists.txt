# Recording tests: writer/reader round trips, truncation, damage, the background recorder, and
# conformance with an independent MCAP reader (npm @mcap/core).
cohort_test(record_test
            SOURCES roundtrip_test.cpp truncation_test.cpp damage_test.cpp recorder_test.cpp run_recording_test.cpp
                    replay_source_test.cpp open_or_report_test.cpp merge_test.cpp
            DEPS cohort_record cohort_msgs)

# Conformance: recordings written here are read by npm's @mcap/core (pinned in conformance/),
# which needs node, npm, and the zstd and lz4 command-line tools.
add_executable(record_conformance_writer conformance/write_recordings.cpp)
target_link_libraries(record_conformance_writer PRIVATE cohort_record cohort_msgs)
cohort_warnings(record_conformance_writer)
find_program(NODE_EXECUTABLE node)
find_program(NPM_EXECUTABLE npm)
set(conformance_work ${CMAKE_CURRENT_BINARY_DIR}/conformance)
foreach(f package.json package-lock.json conformance.mjs)
  configure_file(conformance/${f} ${conformance_work}/${f} COPYONLY)
endforeach()
# Without node or npm the driver fails with a message saying so (never a silent skip).
add_test(NAME record_conformance_mcap_core
         COMMAND ${CMAKE_COMMAND} -DWORK=${conformance_work} -DWRITER=$<TARGET_FILE:record_conformance_writer>
                 -DNODE=${NODE_EXECUTABLE} -DNPM=${NPM_EXECUTABLE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/conformance/run_conformance.cmake)
set_tests_properties(record_conformance_mcap_core PROPERTIES LABELS "no-sanitize;integration" TIMEOUT 400)
