file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(tests)
  grounded_add_test(test_nodes_learn SOURCES ${tests} LIBS grounded_learn LABELS unit)
endif()
