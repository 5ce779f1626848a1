# `cmake --install`: the `cohort` binary, its live page, the public headers and libraries, and the
# CMake package (find_package(cohort), cmake/package/cohortConfig.cmake.in).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The page the binary looks for at <exe dir>/../share/cohort/web; absent when node was not found.
install(DIRECTORY ${CMAKE_BINARY_DIR}/web/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cohort/web OPTIONAL)
foreach(h ${COHORT_PUBLIC_HEADERS})
  get_filename_component(dir ${h} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cohort/${dir})
endforeach()
set_target_properties(cohort_core PROPERTIES EXPORT_NAME core)
set_target_properties(cohort_msgs PROPERTIES EXPORT_NAME msgs)
set_target_properties(cohort PROPERTIES EXPORT_NAME cohort)
install(TARGETS cohort_core cohort_msgs EXPORT cohortTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cohort)
install(TARGETS cohort EXPORT cohortTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(pkg_dir ${CMAKE_INSTALL_LIBDIR}/cmake/cohort)
install(EXPORT cohortTargets NAMESPACE cohort:: DESTINATION ${pkg_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/package/cohortConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/package/cohortConfig.cmake INSTALL_DESTINATION ${pkg_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/cohortConfigVersion.cmake
                                 COMPATIBILITY ExactVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/cohortConfig.cmake
              ${PROJECT_BINARY_DIR}/package/cohortConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/package/cohort_plugin_abi.cpp.in
        DESTINATION ${pkg_dir})
