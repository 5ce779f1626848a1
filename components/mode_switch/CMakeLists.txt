# mode_switch: the target / leader state machine (framework-free) and its component wrapper.
cohort_library(cohort_mode_switch_algo SOURCES mode_machine.cpp)
cohort_library(cohort_mode_switch SOURCES mode_switch.cpp link_dropout.cpp register.cpp DEPS cohort_core cohort_msgs cohort_mode_switch_algo)
set(COHORT_COMPONENT_LIBS ${COHORT_COMPONENT_LIBS} cohort_mode_switch PARENT_SCOPE)
# GCC 12 reports a false stringop-overflow in msg_type<BodyVelocity>'s CDR comparison as inlined
# here (GCC bug 107138, the one cohort_test silences for tests).
set_source_files_properties(link_dropout.cpp PROPERTIES COMPILE_OPTIONS -Wno-stringop-overflow)
