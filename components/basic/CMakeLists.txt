cohort_library(cohort_basic SOURCES basic.cpp DEPS cohort_core cohort_msgs)
set(COHORT_COMPONENT_LIBS ${COHORT_COMPONENT_LIBS} cohort_basic PARENT_SCOPE)
