file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
grounded_add_test(test_nodes_numeric SOURCES ${tests} LIBS grounded_numeric LABELS unit)
