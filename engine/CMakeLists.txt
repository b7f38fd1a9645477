# The engine: packets, types, contracts, registry, graph loading, scheduler,
# record/replay log. Shared so that the CLI, the node library and out-of-tree
# plugins all see one node registry.
file(GLOB engine_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(grounded_engine SHARED ${engine_sources})
add_library(grounded::engine ALIAS grounded_engine)
target_include_directories(grounded_engine PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/grounded>)
target_link_libraries(grounded_engine PUBLIC nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE yaml-cpp ZLIB::ZLIB ${CMAKE_DL_LIBS})
