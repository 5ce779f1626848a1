# The scheduler: core only (and threads for pacing).
cohort_library(cohort_exec SOURCES executor.cpp DEPS cohort_core Threads::Threads)
