# leader_planner: the search pattern, OMPL planning with libccd collision checks and the path
# tracker (cohort_leader_planner_algo, no framework), and the two component wrappers.
find_package(ompl REQUIRED)
find_package(ccd REQUIRED)

# omplConfig.cmake lists Boost libraries by absolute path, some of which no Debian package installs;
# libompl.so carries its own Boost dependencies, so keep only what exists. Its include list also
# names /usr/include, which as a system directory breaks libstdc++'s #include_next: use only OMPL's own.
set(cohort_ompl_libs "")
foreach(lib ${OMPL_LIBRARIES})
  if(NOT IS_ABSOLUTE "${lib}" OR EXISTS "${lib}")
    list(APPEND cohort_ompl_libs "${lib}")
  endif()
endforeach()

cohort_library(cohort_leader_planner_algo
               SOURCES obstacle_map.cpp search_pattern.cpp ompl_planner.cpp search_planner.cpp path_tracker.cpp
                       silent_robots.cpp approach_planner.cpp
               DEPS cohort_geometry PRIVATE_DEPS ${cohort_ompl_libs} ccd Eigen3::Eigen)
target_include_directories(cohort_leader_planner_algo SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})

cohort_library(cohort_leader_planner SOURCES leader_planner.cpp path_follower.cpp approach.cpp world_inputs.cpp register.cpp
               DEPS cohort_core cohort_msgs cohort_leader_planner_algo)
set(COHORT_COMPONENT_LIBS ${COHORT_COMPONENT_LIBS} cohort_leader_planner PARENT_SCOPE)
