# Algorithm tests (no engine; the rendered-scene test uses sim/render) and
# node-through-graph tests.
grounded_add_test(test_nodes_vision
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tracker_test.cc ${CMAKE_CURRENT_SOURCE_DIR}/flow_cap_test.cc
          ${CMAKE_CURRENT_SOURCE_DIR}/object_crop_test.cc ${CMAKE_CURRENT_SOURCE_DIR}/render_test.cc
  LIBS grounded_vision grounded_sim LABELS unit)
grounded_add_test(test_nodes_vision_graph
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/vision_graph_test.cc
  LIBS grounded_nodes grounded_engine LABELS graph)
