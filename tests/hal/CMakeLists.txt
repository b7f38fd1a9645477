file(GLOB hal_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
grounded_add_test(test_hal SOURCES ${hal_tests} LIBS grounded_hal grounded_vision LABELS unit)
# wam_udp_test spawns the emulator process.
add_dependencies(test_hal grounded_wam_emulator)
target_compile_definitions(test_hal PRIVATE GROUNDED_WAM_EMULATOR="$<TARGET_FILE:grounded_wam_emulator>")
