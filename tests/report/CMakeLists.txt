# Recording analysis (tools/report): CSV export, formation metrics and plots, on a recording
# written here with known values; and the `cohort` commands end to end.
add_library(report_fixture STATIC fixture_recording.cpp)
target_link_libraries(report_fixture PUBLIC cohort_record cohort_msgs)
target_include_directories(report_fixture PUBLIC ${PROJECT_SOURCE_DIR})
cohort_warnings(report_fixture)

cohort_test(report_test SOURCES export_test.cpp known_types_test.cpp metrics_test.cpp DEPS cohort_report report_fixture nlohmann_json::nlohmann_json LABELS unit)
cohort_test(report_cli_test SOURCES cli_report_test.cpp DEPS report_fixture cohort_test_support nlohmann_json::nlohmann_json LABELS e2e)
add_dependencies(report_cli_test cohort)
