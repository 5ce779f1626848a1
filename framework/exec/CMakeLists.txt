# The scheduler: core only (and threads for pacing).
cohort_library(cohort_exec SOURCES executor.cpp lockstep.cpp consumer_reads.cpp pacer.cpp partition.cpp tick_order.cpp tracer.cpp DEPS cohort_core Threads::Threads)
