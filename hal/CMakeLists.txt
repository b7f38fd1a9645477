# grounded::hal — the robot interfaces, the `sim` binding and the behaviours (issue 6).
# Plain library: no engine headers (node adapters come later).
file(GLOB_RECURSE hal_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(grounded_hal STATIC ${hal_sources})
add_library(grounded::hal ALIAS grounded_hal)
target_include_directories(grounded_hal PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(grounded_hal PUBLIC grounded_sim Eigen3::Eigen)
