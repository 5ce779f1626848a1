# NMPFC tests: the algorithm library alone (models, cost, optimizer, allocations, closed loop)
# and the component through the Harness.
cohort_library(nmpfc_test_loop SOURCES closed_loop.cpp DEPS cohort_nmpfc_algo)

cohort_test(nmpfc_algo_test SOURCES models_test.cpp cost_test.cpp optimizer_test.cpp team_test.cpp still_target_test.cpp
          follow_side_test.cpp
          DEPS cohort_nmpfc_algo)
cohort_test(nmpfc_alloc_test SOURCES alloc_test.cpp DEPS cohort_nmpfc_algo)
cohort_test(nmpfc_closed_loop_test SOURCES closed_loop_test.cpp DEPS nmpfc_test_loop)
cohort_test(nmpfc_component_test SOURCES component_test.cpp DEPS cohort_nmpfc)

# The evidence table of components/nmpfc/README.md (an executable, not a test).
add_executable(nmpfc_ablation ablation.cpp)
target_link_libraries(nmpfc_ablation PRIVATE nmpfc_test_loop)
cohort_warnings(nmpfc_ablation)
cohort_test(nmpfc_boundary_test SOURCES boundary_test.cpp DEPS cohort_nmpfc_algo)
cohort_test(nmpfc_boundary_component_test SOURCES boundary_component_test.cpp DEPS cohort_nmpfc)
cohort_test(nmpfc_follow_rest_test SOURCES follow_rest_test.cpp DEPS nmpfc_test_loop)
cohort_test(nmpfc_detour_component_test SOURCES detour_component_test.cpp DEPS cohort_nmpfc)
