# components/: robotics. Each folder is one component family: an algorithm library that knows
# Eigen (and its own outside library) but not the framework, and a thin wrapper component.
cohort_library(cohort_msgs SOURCES msgs/world_reading.cpp DEPS cohort_core)

# Every component family folder that exists is built. A family that registers components defines
# cohort_<name> with a function register_<name>(Registry&) and appends cohort_<name> to
# COHORT_COMPONENT_LIBS (PARENT_SCOPE); a pure library (metrics) does not.
set(COHORT_COMPONENT_FAMILIES geometry basic metrics nmpfc omni_plant vision estimator leader_planner mode_switch)
if(COHORT_MINIMAL)  # framework work: only the basic components
  set(COHORT_COMPONENT_FAMILIES basic)
endif()
set(COHORT_COMPONENT_LIBS "")
foreach(family ${COHORT_COMPONENT_FAMILIES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${family}/CMakeLists.txt)
    add_subdirectory(${family})
  endif()
endforeach()

# The list of all components the `cohort` binary knows, generated from what was built.
set(reg_decls "")
set(reg_calls "")
foreach(lib ${COHORT_COMPONENT_LIBS})
  string(REPLACE "cohort_" "" fam ${lib})
  string(APPEND reg_decls "void register_${fam}(Registry& r);\n")
  string(APPEND reg_calls "  register_${fam}(r);\n")
endforeach()
configure_file(all_components.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/all_components.cpp @ONLY)
cohort_library(cohort_components SOURCES ${CMAKE_CURRENT_BINARY_DIR}/all_components.cpp
               DEPS cohort_core ${COHORT_COMPONENT_LIBS})
