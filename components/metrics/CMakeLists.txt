# metrics: formation metrics over poses and time series. A pure library (no framework, no
# messages, no component): used by the scenario tests and the recording tools.
cohort_library(cohort_metrics SOURCES formation_metrics.cpp)
