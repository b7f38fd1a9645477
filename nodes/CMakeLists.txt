# Each family folder builds its algorithm library (grounded_<family>) with
# grounded_algorithm_library(); its *_node.cc adapters are gathered here into
# one shared library so that every node registration survives linking.
grounded_subdirectories()

get_property(node_sources GLOBAL PROPERTY GROUNDED_NODE_SOURCES)
get_property(node_families GLOBAL PROPERTY GROUNDED_NODE_FAMILIES)
add_library(grounded_nodes SHARED ${node_sources} ${CMAKE_CURRENT_SOURCE_DIR}/nodes_anchor.cc)
add_library(grounded::nodes ALIAS grounded_nodes)
target_link_libraries(grounded_nodes PUBLIC grounded_engine ${node_families}
  # nodes/data/image_types_node.cc registers the OpenCV image types.
  PRIVATE grounded_opencv_core)
set_target_properties(grounded_nodes PROPERTIES OUTPUT_NAME grounded_nodes)
