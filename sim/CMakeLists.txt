# The ODE world (issue 5). Knows nothing of nodes or the engine.
# Sources in any sub-folder (world, robot, objects, render, sound, ...) are
# picked up; -ffp-contract=off is set project-wide for bit-identical physics.
file(GLOB_RECURSE sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(sim_sources)
  add_library(grounded_sim STATIC ${sim_sources})
  target_include_directories(grounded_sim PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/grounded>)
  target_link_libraries(grounded_sim PUBLIC Eigen3::Eigen PkgConfig::ODE yaml-cpp
    grounded_opencv_core grounded_opencv_imgproc grounded_opencv_imgcodecs Threads::Threads)
  target_compile_definitions(grounded_sim PUBLIC GROUNDED_SIM_DATA_DIR="${PROJECT_SOURCE_DIR}/graphs")
else()
  add_library(grounded_sim INTERFACE)
endif()
add_library(grounded::sim ALIAS grounded_sim)
