file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
# Node-adapter tests run graphs: own executable, linking the engine and nodes.
file(GLOB node_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_node_test.cc)
list(FILTER tests EXCLUDE REGEX "_node_test\\.cc$")
grounded_add_test(test_nodes_sequence SOURCES ${tests} LIBS grounded_sequence LABELS unit)
if(node_tests)
  grounded_add_test(test_nodes_sequence_graph SOURCES ${node_tests} LIBS grounded_nodes grounded_engine LABELS graph)
endif()
