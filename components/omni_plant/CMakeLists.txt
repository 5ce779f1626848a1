# omni_plant: the simulated world. Simbody stays inside simbody_world.cpp, compiled with -UNDEBUG:
# Debian's SimTKcommon is built without NDEBUG, and its State changes layout under NDEBUG.
find_package(Simbody REQUIRED)

# The world: configuration and Simbody physics; knows nothing of the framework.
cohort_library(cohort_omni_plant_algo SOURCES world_spec.cpp simbody_world.cpp
               DEPS cohort_geometry PRIVATE_DEPS SimTKsimbody SimTKmath SimTKcommon)
set_source_files_properties(simbody_world.cpp PROPERTIES COMPILE_OPTIONS "-UNDEBUG")

# The component wrapper.
cohort_library(cohort_omni_plant SOURCES omni_plant.cpp register.cpp
               DEPS cohort_core cohort_msgs PRIVATE_DEPS cohort_omni_plant_algo)

set(COHORT_COMPONENT_LIBS ${COHORT_COMPONENT_LIBS} cohort_omni_plant PARENT_SCOPE)
