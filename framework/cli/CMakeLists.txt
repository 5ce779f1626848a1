# The `cohort` executable: the one place where the framework meets the components (through the
# link-time hook register_all_components, so no framework file includes components/).
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/framework/cli/version.h @ONLY)
add_executable(cohort main.cpp load.cpp progress.cpp cmd_run.cpp cmd_inspect.cpp cmd_info.cpp cmd_replay.cpp
                      cmd_rerun.cpp run_support.cpp live_run.cpp replay_player.cpp cmd_idl.cpp dds_run.cpp
                      processes.cpp lockstep_run.cpp wall_peers.cpp spawn.cpp supervisor.cpp cmd_launch.cpp
                      check_partition.cpp lockstep_exports.cpp net_record.cpp cmd_record.cpp plugins.cpp
                      cmd_merge.cpp graph_args.cpp)
target_include_directories(cohort PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(cohort PRIVATE cohort_graph cohort_exec cohort_components cohort_report cohort_record cohort_live
                                     cohort_dds CLI11::CLI11 ${CMAKE_DL_LIBS})
# ENABLE_EXPORTS: the component libraries it loads (framework/core/plugin.h) link no framework
# code; they bind to this binary's, and so share its message types (one MsgType per type).
set_target_properties(cohort PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} ENABLE_EXPORTS ON)
cohort_warnings(cohort)
