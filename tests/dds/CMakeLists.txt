# framework/dds: the sertype and names without a network (unit), the bridge between real
# `cohort run --dds` processes, a foreign writer and a program built by idlc, and graphs split into
# processes (`cohort run --process`, `cohort launch`; e2e).
cohort_test(dds_codec_test SOURCES codec_test.cpp DEPS cohort_dds cohort_msgs)
cohort_test(dds_bridge_test SOURCES bridge_test.cpp child_process.cpp DEPS cohort_dds cohort_msgs cohort_test_support
            LABELS "e2e")
add_dependencies(dds_bridge_test cohort)
cohort_test(dds_split_test SOURCES split_test.cpp launch_test.cpp split_support.cpp child_process.cpp
            DEPS cohort_record cohort_test_support cohort_test_graph_run LABELS "e2e")
add_dependencies(dds_split_test cohort)
# 26 s of the demo on the wall clock: too slow under the sanitizers to keep its pace.
cohort_test(dds_demo_split_test SOURCES demo_split_test.cpp split_support.cpp child_process.cpp
            DEPS cohort_record cohort_test_support nlohmann_json::nlohmann_json LABELS "e2e" "no-sanitize")
add_dependencies(dds_demo_split_test cohort)
