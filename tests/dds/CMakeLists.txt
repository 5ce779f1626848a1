# framework/dds: the sertype and names without a network (unit), and the bridge between real
# `cohort run --dds` processes, a foreign writer and a program built by idlc (e2e).
cohort_test(dds_codec_test SOURCES codec_test.cpp DEPS cohort_dds cohort_msgs)
cohort_test(dds_bridge_test SOURCES bridge_test.cpp child_process.cpp DEPS cohort_dds cohort_msgs cohort_test_support
            LABELS "e2e")
add_dependencies(dds_bridge_test cohort)
cohort_test(dds_record_test SOURCES record_test.cpp child_process.cpp
            DEPS cohort_dds cohort_record cohort_msgs cohort_test_support LABELS "e2e")
add_dependencies(dds_record_test cohort)
