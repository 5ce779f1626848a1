# The scheduler: core only (and threads for pacing).
cohort_library(cohort_exec SOURCES executor.cpp pacer.cpp tracer.cpp DEPS cohort_core Threads::Threads)
