# tools/: code that needs both the framework and the robotics components, for the `cohort`
# binary (recording analysis: export, metrics, plot). It may include framework/ and components/;
# nothing but the cohort executable and tests links it.
add_subdirectory(report)
