# framework/dds: the sertype and names without a network (unit), the bridge between real
# `cohort run --dds` processes, a foreign writer and a program built by idlc, and graphs split into
# processes (`cohort run --process`, `cohort launch`; e2e).
cohort_test(dds_codec_test SOURCES codec_test.cpp DEPS cohort_dds cohort_msgs)
cohort_test(dds_bridge_test SOURCES bridge_test.cpp child_process.cpp dds_peer.cpp DEPS cohort_dds cohort_msgs cohort_test_support
            LABELS "e2e")
add_dependencies(dds_bridge_test cohort)
cohort_test(dds_split_test SOURCES split_test.cpp launch_test.cpp split_support.cpp child_process.cpp
            DEPS cohort_record cohort_test_support cohort_test_graph_run LABELS "e2e")
add_dependencies(dds_split_test cohort)
# 30 s of the demo on the wall clock: too slow under the sanitizers to keep its pace, and run
# alone, since the leader's search (OMPL, time-limited) finds the ball later on a loaded machine.
cohort_test(dds_demo_split_test SOURCES demo_split_test.cpp split_support.cpp child_process.cpp
            DEPS cohort_record cohort_test_support nlohmann_json::nlohmann_json LABELS "e2e" "no-sanitize" SERIAL)
add_dependencies(dds_demo_split_test cohort)

# Teams split into processes on the wall clock (bash drivers; e2e_lib.sh): a robot killed with
# SIGKILL and restarted, and the team across two network namespaces with and without packet loss
# (root, ip and nft needed; the driver fails saying so). Each runs four cohort processes paced
# by the wall clock, so they run alone (RUN_SERIAL): timings on a 2-core machine are the point.
find_program(BASH_EXECUTABLE bash REQUIRED)
set(dds_e2e_out ${CMAKE_CURRENT_BINARY_DIR}/e2e)
foreach(t follower_killed leader_killed)
  add_test(NAME dds_${t}
           COMMAND ${BASH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.sh $<TARGET_FILE:cohort>
                   ${PROJECT_SOURCE_DIR} ${dds_e2e_out}/${t})
  # Kill times are set on the wall clock from the start: under the sanitizers the processes may
  # still be in their start barrier then, where a lost peer fails the run by design.
  set_tests_properties(dds_${t} PROPERTIES LABELS "e2e;no-sanitize" TIMEOUT 120 RUN_SERIAL TRUE)
endforeach()
foreach(loss 0 20)
  add_test(NAME dds_netns_loss${loss}
           COMMAND ${BASH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/netns_test.sh $<TARGET_FILE:cohort>
                   ${PROJECT_SOURCE_DIR} ${dds_e2e_out}/netns_loss${loss} ${loss})
  set_tests_properties(dds_netns_loss${loss} PROPERTIES LABELS "e2e" TIMEOUT 120 RUN_SERIAL TRUE)
endforeach()
cohort_test(dds_record_test SOURCES record_test.cpp child_process.cpp dds_peer.cpp
            DEPS cohort_dds cohort_record cohort_msgs cohort_test_support LABELS "e2e")
add_dependencies(dds_record_test cohort)
