file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(FILTER tests EXCLUDE REGEX "_node_test\\.cc$")
grounded_add_test(test_nodes_eval SOURCES ${tests} LIBS grounded_eval LABELS unit)

# The node adapters, each run through a graph (engine + node library).
file(GLOB node_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_node_test.cc)
if(node_tests)
  grounded_add_test(test_nodes_eval_graph SOURCES ${node_tests} LIBS grounded_nodes grounded_engine LABELS unit)
endif()
