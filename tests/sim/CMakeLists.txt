file(GLOB_RECURSE sim_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(sim_tests)
  grounded_add_test(test_sim SOURCES ${sim_tests} LIBS grounded_sim LABELS unit)
endif()
