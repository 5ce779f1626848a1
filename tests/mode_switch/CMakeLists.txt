cohort_test(mode_machine_test SOURCES mode_machine_test.cpp DEPS cohort_mode_switch_algo)
cohort_test(mode_switch_test SOURCES mode_switch_test.cpp link_dropout_test.cpp
            DEPS cohort_mode_switch cohort_core cohort_msgs)
