file(GLOB engine_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(engine_tests)
  grounded_add_test(test_engine SOURCES ${engine_tests} LIBS grounded_engine grounded_nodes LABELS unit)
endif()
