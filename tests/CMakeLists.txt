include(GoogleTest)

# Helpers shared by the end-to-end tests of several folders.
add_subdirectory(support)

# Framework tests live in tests/framework; each component family keeps its tests in tests/<family>/.
cohort_test(core_test SOURCES framework/core_test.cpp DEPS cohort_core cohort_msgs cohort_basic)
cohort_test(graph_bad_test SOURCES framework/graph_bad_test.cpp DEPS cohort_graph cohort_basic)
cohort_test(graph_limits_test SOURCES framework/graph_limits_test.cpp DEPS cohort_graph cohort_basic)
cohort_test(exec_test SOURCES framework/exec_test.cpp DEPS cohort_graph cohort_exec cohort_basic)
cohort_test(delivery_test SOURCES framework/delivery_test.cpp DEPS cohort_graph cohort_msgs cohort_basic)
cohort_test(external_test SOURCES framework/external_test.cpp DEPS cohort_graph cohort_exec cohort_msgs)
if(NOT COHORT_MINIMAL)  # splits the paper's team
  cohort_test(lockstep_test SOURCES framework/lockstep_test.cpp DEPS cohort_test_graph_run)
  cohort_test(consumer_reads_test SOURCES framework/consumer_reads_test.cpp DEPS cohort_test_graph_run)
endif()
cohort_test(cli_test SOURCES framework/cli_test.cpp DEPS cohort_core cohort_test_support LABELS "e2e")
cohort_test(reference_test SOURCES framework/reference_test.cpp DEPS cohort_test_support LABELS "e2e")
add_dependencies(reference_test cohort)
add_dependencies(cli_test cohort)
cohort_test(param_decl_test SOURCES framework/param_decl_test.cpp DEPS cohort_core cohort_msgs)
# Misdeclared parameters do not compile: each case of framework/param_decl_misuse.cpp is compiled.
add_test(NAME param_decl_misuse COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/framework/param_decl_misuse_check.sh
                                        ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR})
set_tests_properties(param_decl_misuse PROPERTIES LABELS "unit")

add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS "unit")
add_test(NAME format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format PROPERTIES LABELS "unit")

file(GLOB family_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${family_dirs})
  get_filename_component(dirname ${dir} NAME)
  if(COHORT_MINIMAL AND NOT dirname STREQUAL "framework" AND NOT dirname STREQUAL "record")
    continue()
  endif()
  if(dirname STREQUAL "support")
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The graph JSON Schema, checked by an independent implementation (Ajv) on every graph file.
add_test(NAME graph_schema COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/framework/schema/run_schema_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(graph_schema PROPERTIES LABELS "unit;no-sanitize" TIMEOUT 300)
