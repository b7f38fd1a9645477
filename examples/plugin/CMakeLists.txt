# An out-of-tree node library: builds against an installed grounded.
#   cmake -S examples/plugin -B build-plugin -DCMAKE_PREFIX_PATH=<grounded prefix>
#   cmake --build build-plugin
#   grounded run --plugin build-plugin/libscale_nodes.so examples/plugin/scale.yaml
#   ctest --test-dir build-plugin    # the graph's results against expected/ (docs/testing.md)
cmake_minimum_required(VERSION 3.25)
project(grounded_plugin_example CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(grounded 0.1 REQUIRED)

add_library(scale_nodes MODULE scale_node.cc)
target_link_libraries(scale_nodes PRIVATE grounded::engine grounded::data)

# A test that pins what the graph computes: run it with the plugin, then `grounded diff` its
# results (provenance aside) against the ones kept in expected/. Regenerate those on purpose only:
#   grounded run --plugin build-plugin/libscale_nodes.so scale.yaml --out expected
# (the file kept here has its provenance, which diff ignores, taken out).
enable_testing()
add_test(NAME scale_graph_runs
         COMMAND grounded::grounded run --quiet --plugin $<TARGET_FILE:scale_nodes>
                 ${CMAKE_CURRENT_SOURCE_DIR}/scale.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/scale_run)
add_test(NAME scale_results_unchanged
         COMMAND grounded::grounded diff ${CMAKE_CURRENT_SOURCE_DIR}/expected ${CMAKE_CURRENT_BINARY_DIR}/scale_run)
set_tests_properties(scale_graph_runs PROPERTIES FIXTURES_SETUP scale_run)
set_tests_properties(scale_results_unchanged PROPERTIES FIXTURES_REQUIRED scale_run)
