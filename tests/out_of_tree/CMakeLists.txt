# examples/out_of_tree built against an installation of this build, as a user's repository would
# be, and run with the installed `cohort`; plus the component libraries `cohort` must refuse.
# no-sanitize: under the sanitizers the example would link an instrumented installation from a
# separate project, which is not what this checks (and ASan's ODR check may object to the
# message-type statics the binary and the library both carry).
add_test(NAME out_of_tree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_check.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${CMAKE_COMMAND} ${CMAKE_CXX_COMPILER})
set_tests_properties(out_of_tree PROPERTIES LABELS "e2e;no-sanitize" TIMEOUT 600)
