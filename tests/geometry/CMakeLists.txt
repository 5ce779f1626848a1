cohort_test(shapes_test SOURCES shapes_test.cpp DEPS cohort_geometry)
