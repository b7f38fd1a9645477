file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(grounded ${cli_sources})
# opencv_core: commands.cc switches OpenCV's own thread pool off (the engine's threads are the parallelism).
target_link_libraries(grounded PRIVATE grounded_engine grounded_nodes grounded_opencv_core CLI11::CLI11)
# The built-in nodes register from static initialisers in libgrounded_nodes;
# --no-as-needed keeps the library linked even though main() calls none of it.
target_link_options(grounded PRIVATE -Wl,--no-as-needed)
set_target_properties(grounded PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
  BUILD_RPATH "${PROJECT_BINARY_DIR}/lib" INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
