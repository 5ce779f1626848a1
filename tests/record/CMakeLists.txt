# Recording tests: writer/reader round trips, truncation, damage, the background recorder, and
# conformance with an independent MCAP reader (npm @mcap/core).
cohort_test(record_test
            SOURCES roundtrip_test.cpp truncation_test.cpp damage_test.cpp recorder_test.cpp
            DEPS cohort_record cohort_msgs)
