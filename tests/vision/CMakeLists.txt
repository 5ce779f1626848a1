cohort_test(camera_model_test SOURCES camera_model_test.cpp DEPS cohort_vision_algo)
cohort_test(vision_test SOURCES vision_test.cpp DEPS cohort_vision)
