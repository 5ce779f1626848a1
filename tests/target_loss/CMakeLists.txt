# Closed-loop runs of the target-loss scenarios (graphs/target_loss/, graphs/demo.yaml) and of the
# paper's Sim 3 with every real component.
cohort_library(cohort_target_loss_run SOURCES target_loss_run.cpp
               DEPS cohort_metrics cohort_graph cohort_exec cohort_components cohort_msgs GTest::gtest)
target_compile_definitions(cohort_target_loss_run PRIVATE COHORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cohort_test(target_loss_test SOURCES target_loss_test.cpp DEPS cohort_target_loss_run cohort_leader_planner_algo
            LABELS integration)
