find_package(ompl REQUIRED)

cohort_test(leader_planner_algo_test
            SOURCES obstacle_map_test.cpp search_pattern_test.cpp ompl_planner_test.cpp
                    search_planner_test.cpp path_tracker_test.cpp approach_planner_test.cpp
            DEPS cohort_leader_planner_algo)
# The determinism test disturbs OMPL's process-wide seed generator directly.
target_include_directories(leader_planner_algo_test SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})

cohort_test(leader_planner_component_test SOURCES leader_planner_test.cpp path_follower_test.cpp approach_test.cpp
            DEPS cohort_leader_planner cohort_core cohort_msgs)
