file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
# Node-adapter tests run graphs: they link the engine and the node library and
# live in their own executable, so the algorithm tests keep their own deps.
file(GLOB node_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_node_test.cc)
list(FILTER tests EXCLUDE REGEX "_node_test\\.cc$")
if(tests)
  grounded_add_test(test_nodes_audio SOURCES ${tests} LIBS grounded_audio LABELS unit)
endif()
if(node_tests)
  grounded_add_test(test_nodes_audio_graph SOURCES ${node_tests} LIBS grounded_nodes grounded_engine LABELS graph)
endif()
