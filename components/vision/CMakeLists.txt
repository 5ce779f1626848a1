# vision: the camera model (cohort_vision_algo: eq. 15-17, line of sight through the shared
# cohort_geometry, seeded noise; no framework) and its component wrapper.
cohort_library(cohort_vision_algo SOURCES observation_model.cpp line_of_sight.cpp rng.cpp camera.cpp
               PRIVATE_DEPS cohort_geometry)
cohort_library(cohort_vision SOURCES vision.cpp register.cpp DEPS cohort_core cohort_msgs cohort_vision_algo)

set(COHORT_COMPONENT_LIBS ${COHORT_COMPONENT_LIBS} cohort_vision PARENT_SCOPE)
