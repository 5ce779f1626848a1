# The NMPFC: an algorithm library that knows Eigen and not the framework, and the thin component.
cohort_library(cohort_nmpfc_algo
  SOURCES models.cpp covariance.cpp settings.cpp scene.cpp cost.cpp limits.cpp controller.cpp
  DEPS Eigen3::Eigen)
