# Algorithm tests (no engine) and node-through-graph tests.
grounded_add_test(test_nodes_vision
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tracker_test.cc ${CMAKE_CURRENT_SOURCE_DIR}/flow_cap_test.cc
          ${CMAKE_CURRENT_SOURCE_DIR}/object_crop_test.cc
  LIBS grounded_vision LABELS unit)
grounded_add_test(test_nodes_vision_graph
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/vision_graph_test.cc
  LIBS grounded_nodes grounded_engine LABELS graph)
