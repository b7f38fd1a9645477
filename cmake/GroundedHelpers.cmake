# grounded_algorithm_library(FAMILY <name> [DEPS <targets>...])
#   Builds nodes/<name>/*.cc, except the engine adapters (*_node.cc), into the
#   static library grounded_<name>. Algorithms compile without the engine; the
#   adapters are collected into grounded_nodes (nodes/CMakeLists.txt).
function(grounded_algorithm_library)
  cmake_parse_arguments(ARG "" "FAMILY" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  list(FILTER sources EXCLUDE REGEX "_node\\.cc$")
  if(sources)
    add_library(grounded_${ARG_FAMILY} STATIC ${sources})
  else()
    add_library(grounded_${ARG_FAMILY} INTERFACE)
  endif()
  add_library(grounded::${ARG_FAMILY} ALIAS grounded_${ARG_FAMILY})
  if(sources)
    target_include_directories(grounded_${ARG_FAMILY} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/grounded>)
    target_link_libraries(grounded_${ARG_FAMILY} PUBLIC ${ARG_DEPS})
  else()
    target_include_directories(grounded_${ARG_FAMILY} INTERFACE
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/grounded>)
    target_link_libraries(grounded_${ARG_FAMILY} INTERFACE ${ARG_DEPS})
  endif()
  file(GLOB adapters CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_node.cc)
  set_property(GLOBAL APPEND PROPERTY GROUNDED_NODE_SOURCES ${adapters})
  set_property(GLOBAL APPEND PROPERTY GROUNDED_NODE_FAMILIES grounded_${ARG_FAMILY})
endfunction()

# grounded_add_test(<name> SOURCES <files>... LIBS <targets>... [LABELS <labels>...])
#   A GoogleTest executable whose cases are registered with CTest one by one.
#   Tests run from the build tree; GROUNDED_SOURCE_DIR points at the checkout so
#   that a test can find its YAML cases and data files.
function(grounded_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  # Node libraries register from static initialisers: keep them linked even
  # when the test calls none of their functions.
  target_link_options(${name} PRIVATE -Wl,--no-as-needed)
  target_compile_definitions(${name} PRIVATE
    GROUNDED_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GROUNDED_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS "${ARG_LABELS}"
    DISCOVERY_TIMEOUT 60)
endfunction()

# grounded_subdirectories(): add_subdirectory for every child folder that has
# a CMakeLists.txt, so a new family or test folder needs no edit here.
macro(grounded_subdirectories)
  file(GLOB _children LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT _children)
  foreach(_child ${_children})
    if(IS_DIRECTORY ${_child} AND EXISTS ${_child}/CMakeLists.txt)
      add_subdirectory(${_child})
    endif()
  endforeach()
endmacro()

# grounded_add_bench(<name> SOURCES <files>... LIBS <targets>...)
#   A Google Benchmark executable under bench/. Speed is measured here, never
#   asserted by a test.
function(grounded_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main)
endfunction()
