file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
grounded_add_test(test_nodes_sequence SOURCES ${tests} LIBS grounded_sequence LABELS unit)
