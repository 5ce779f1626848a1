include(GoogleTest)

# Framework tests live here; each component family keeps its tests in tests/<family>/.
cohort_test(core_test SOURCES framework/core_test.cpp DEPS cohort_core cohort_msgs)

file(GLOB family_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${family_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_executable(dump_diags framework/dump_diags.cpp)
target_link_libraries(dump_diags PRIVATE cohort_graph cohort_basic)
cohort_test(graph_bad_test SOURCES framework/graph_bad_test.cpp DEPS cohort_graph cohort_basic)
