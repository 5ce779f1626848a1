# Closed-loop runs of the paper's scenarios (graphs/paper/) with the real components.
cohort_library(cohort_world_test_run SOURCES scenario_run.cpp team_starts.cpp team_outcome.cpp rest_outcome.cpp
               DEPS cohort_test_graph_run cohort_metrics cohort_graph cohort_exec cohort_components cohort_msgs GTest::gtest)
target_compile_definitions(cohort_world_test_run PRIVATE COHORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cohort_test(paper_scenarios_test SOURCES paper_scenarios_test.cpp DEPS cohort_world_test_run LABELS integration)

# The per-scenario, per-seed figures of components/nmpfc/README.md (not a test).
add_executable(world_scenario_report scenario_report.cpp)
target_link_libraries(world_scenario_report PRIVATE cohort_world_test_run)
cohort_warnings(world_scenario_report)
target_compile_options(world_scenario_report PRIVATE -Wno-stringop-overflow)

# graphs/team/team.yaml from random starts, 2 to 12 robots: the table of its thresholds (not a test).
add_executable(world_team_report team_report.cpp)
target_link_libraries(world_team_report PRIVATE cohort_world_test_run)
cohort_warnings(world_team_report)
target_compile_options(world_team_report PRIVATE -Wno-stringop-overflow)
cohort_test(team_test SOURCES team_test.cpp DEPS cohort_world_test_run LABELS integration)

# Noisy cameras, a still ball: the robots come to rest (the table over ten jittered starts; not a test).
add_executable(world_rest_report rest_report.cpp)
target_link_libraries(world_rest_report PRIVATE cohort_world_test_run)
cohort_warnings(world_rest_report)
cohort_test(rest_test SOURCES rest_test.cpp DEPS cohort_world_test_run LABELS integration)
