# geometry: convex planar shapes and their contact queries through libccd, shared by the families
# (omni_plant contacts, vision line of sight). Algorithm only: no framework, no messages, no
# components registered.
find_package(ccd REQUIRED)

cohort_library(cohort_geometry SOURCES shapes.cpp PRIVATE_DEPS ccd)
