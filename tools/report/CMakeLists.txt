# cohort_report: recording analysis for the `cohort` binary (export, metrics, plot). It needs the
# robotics messages and the metrics library, so with COHORT_MINIMAL (no cohort_metrics) it is
# built with no commands at all.
if(TARGET cohort_metrics)
  cohort_library(cohort_report
                 SOURCES report_commands.cpp cmd_export.cpp known_types.cpp number_text.cpp
                         read_progress.cpp csv_export.cpp cmd_metrics.cpp run_data.cpp formation_series.cpp
                         formation_report.cpp report_format.cpp cmd_plot.cpp plot_data.cpp gnuplot_figures.cpp
                 DEPS cohort_core cohort_record cohort_msgs cohort_metrics cohort_components CLI11::CLI11)
  target_compile_definitions(cohort_report PRIVATE COHORT_REPORT_TOOLS=1)
else()
  cohort_library(cohort_report SOURCES report_commands.cpp DEPS cohort_core CLI11::CLI11)
endif()
