# mode_switch: the target / leader state machine (framework-free) and its component wrapper.
cohort_library(cohort_mode_switch_algo SOURCES mode_machine.cpp)
cohort_library(cohort_mode_switch SOURCES mode_switch.cpp register.cpp DEPS cohort_core cohort_msgs cohort_mode_switch_algo)
set(COHORT_COMPONENT_LIBS ${COHORT_COMPONENT_LIBS} cohort_mode_switch PARENT_SCOPE)
