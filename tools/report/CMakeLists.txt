cohort_library(cohort_report SOURCES report_commands.cpp DEPS cohort_core CLI11::CLI11)
