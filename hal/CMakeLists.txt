# grounded::hal — the robot interfaces, the `sim` binding and the behaviours (issue 6).
# Plain library: no engine headers (node adapters come later).
#
# grounded::kinematics — forward/inverse kinematics on Orocos KDL (hal/kinematics), its own
# library so that tests and benchmarks of the IK need neither the bindings nor the behaviours.
file(GLOB kinematics_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kinematics/*.cc)
add_library(grounded_kinematics STATIC ${kinematics_sources})
add_library(grounded::kinematics ALIAS grounded_kinematics)
target_include_directories(grounded_kinematics PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# grounded_sim for the WAM's DH table (sim::WamModel) and the counter-based generator.
target_link_libraries(grounded_kinematics PUBLIC grounded_sim Eigen3::Eigen PRIVATE PkgConfig::OROCOS_KDL)

file(GLOB_RECURSE hal_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER hal_sources EXCLUDE REGEX "/hal/kinematics/")
list(FILTER hal_sources EXCLUDE REGEX "_main\\.cc$")
add_library(grounded_hal STATIC ${hal_sources})
add_library(grounded::hal ALIAS grounded_hal)
target_include_directories(grounded_hal PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(grounded_hal PUBLIC grounded_sim grounded_kinematics Eigen3::Eigen)

# The emulated WAM as a second process: CAN over UDP on loopback (docs/hal.md, issue 8).
add_executable(grounded_wam_emulator ${CMAKE_CURRENT_SOURCE_DIR}/wam/wam_emulator_main.cc)
set_target_properties(grounded_wam_emulator PROPERTIES OUTPUT_NAME grounded-wam-emulator
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(grounded_wam_emulator PRIVATE grounded_hal)
