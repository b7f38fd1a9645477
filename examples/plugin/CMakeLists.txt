# An out-of-tree node library: builds against an installed grounded.
#   cmake -S examples/plugin -B build-plugin -DCMAKE_PREFIX_PATH=<grounded prefix>
#   cmake --build build-plugin
#   grounded run --plugin build-plugin/libscale_nodes.so examples/plugin/scale.yaml
cmake_minimum_required(VERSION 3.25)
project(grounded_plugin_example CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(grounded 0.1 REQUIRED)

add_library(scale_nodes MODULE scale_node.cc)
target_link_libraries(scale_nodes PRIVATE grounded::engine grounded::data)
