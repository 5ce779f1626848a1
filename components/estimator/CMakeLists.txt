# estimator: the cooperative target tracker (cohort_estimator_algo: Eigen only, no framework) and
# its component wrapper.
cohort_library(cohort_estimator_algo SOURCES cv_filter.cpp target_tracker.cpp DEPS Eigen3::Eigen)
cohort_library(cohort_estimator SOURCES estimator.cpp register.cpp DEPS cohort_core cohort_msgs cohort_estimator_algo)

set(COHORT_COMPONENT_LIBS ${COHORT_COMPONENT_LIBS} cohort_estimator PARENT_SCOPE)
