# The engine: packets, types, contracts, registry, graph loading, scheduler,
# record/replay log. Shared so that the CLI, the node library and out-of-tree
# plugins all see one node registry.
file(GLOB engine_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(grounded_engine SHARED ${engine_sources})
add_library(grounded::engine ALIAS grounded_engine)
set_target_properties(grounded_engine PROPERTIES EXPORT_NAME engine)
target_include_directories(grounded_engine PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  # Installed: <grounded/engine/node.h> for users, "engine/..." inside the headers.
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/grounded>)
target_link_libraries(grounded_engine PUBLIC nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE yaml-cpp ZLIB::ZLIB ${CMAKE_DL_LIBS})

# Provenance: the version, and the git revision the binary was built from, taken at every build
# (cmake/GroundedGitDescribe.cmake) so that it names the commit built, not the one configured.
set(grounded_git_header ${CMAKE_CURRENT_BINARY_DIR}/generated/grounded_git.h)
add_custom_target(grounded_git_describe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${grounded_git_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/GroundedGitDescribe.cmake
  BYPRODUCTS ${grounded_git_header} VERBATIM)
add_dependencies(grounded_engine grounded_git_describe)
target_include_directories(grounded_engine PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/version.cc PROPERTIES COMPILE_DEFINITIONS
  "GROUNDED_VERSION=\"${PROJECT_VERSION}\"")
