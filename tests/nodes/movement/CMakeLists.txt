file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(tests)
  grounded_add_test(test_nodes_movement SOURCES ${tests} LIBS grounded_movement LABELS unit)
endif()
