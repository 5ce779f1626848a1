# The shared reading of the world (components/msgs/world_reading.h).
cohort_test(world_reading_test SOURCES world_reading_test.cpp DEPS cohort_msgs)
