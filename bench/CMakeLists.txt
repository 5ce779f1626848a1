# Benchmarks: every executable lands in build/bench/ (see cohort_bench). Each family keeps its
# benchmarks in bench/<family>/.
file(GLOB family_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${family_dirs})
  get_filename_component(dirname ${dir} NAME)
  if(COHORT_MINIMAL AND NOT dirname STREQUAL "framework" AND NOT dirname STREQUAL "record")
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
