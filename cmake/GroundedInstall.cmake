# Installs the engine, the built-in nodes, the CLI and the headers with a CMake
# package config, so an out-of-tree node library can find_package(grounded).
include(CMakePackageConfigHelpers)

install(TARGETS grounded_engine EXPORT groundedTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/grounded)
# The plain data types (Matrix, Labels, ...) as a header-only target.
set_target_properties(grounded_data PROPERTIES EXPORT_NAME data)
install(TARGETS grounded_data EXPORT groundedTargets)
# The CLI as grounded::grounded, so a project's tests can run graphs and compare their results
# (examples/plugin: add_test(COMMAND grounded::grounded run ...)).
install(TARGETS grounded EXPORT groundedTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS grounded_nodes LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/grounded/engine
  FILES_MATCHING PATTERN "*.h" PATTERN "runtime.h" EXCLUDE PATTERN "replay_source.h" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/nodes/data/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/grounded/nodes/data
  FILES_MATCHING PATTERN "*.h")
install(EXPORT groundedTargets NAMESPACE grounded:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grounded)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/groundedConfig.cmake.in
  ${PROJECT_BINARY_DIR}/groundedConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grounded)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/groundedConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/groundedConfig.cmake ${PROJECT_BINARY_DIR}/groundedConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grounded)
