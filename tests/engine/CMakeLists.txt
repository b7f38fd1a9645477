file(GLOB engine_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
# Test-only node types (test.*), shared with bench/engine.
add_library(grounded_testing_nodes OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/testing_nodes.cc)
target_link_libraries(grounded_testing_nodes PUBLIC grounded_engine grounded_nodes)
grounded_add_test(test_engine SOURCES ${engine_tests} $<TARGET_OBJECTS:grounded_testing_nodes>
  LIBS grounded_engine grounded_nodes LABELS unit)

# The out-of-tree plugin example, built against the installed package.
add_test(NAME plugin_example COMMAND ${PROJECT_SOURCE_DIR}/examples/plugin/check.sh
  ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/test-tmp/plugin)
set_tests_properties(plugin_example PROPERTIES LABELS graph TIMEOUT 300)
