# The NMPFC: an algorithm library that knows Eigen and not the framework (testable and
# benchmarkable alone), and the thin component wrapper around it.
cohort_library(cohort_nmpfc_algo
  SOURCES models.cpp covariance.cpp settings.cpp scene.cpp cost.cpp limits.cpp controller.cpp
          boundary.cpp team.cpp still_target.cpp side.cpp
  DEPS Eigen3::Eigen cohort_geometry)
cohort_library(cohort_nmpfc SOURCES nmpfc_component.cpp register.cpp DEPS cohort_core cohort_msgs cohort_nmpfc_algo)

set(COHORT_COMPONENT_LIBS ${COHORT_COMPONENT_LIBS} cohort_nmpfc PARENT_SCOPE)
