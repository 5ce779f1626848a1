# geometry: the planar point and the disc and box obstacles (nmpfc, leader_planner), and convex
# planar shapes with their contact queries through libccd (omni_plant contacts, vision line of
# sight), shared by the families. Algorithm only: no framework, no messages, no components
# registered.
find_package(ccd REQUIRED)

cohort_library(cohort_geometry SOURCES shapes.cpp PRIVATE_DEPS ccd)
