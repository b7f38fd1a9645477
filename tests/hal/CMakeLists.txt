file(GLOB hal_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
grounded_add_test(test_hal SOURCES ${hal_tests} LIBS grounded_hal grounded_vision LABELS unit)
