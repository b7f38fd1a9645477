# bench_align: all-pairs Needleman–Wunsch GCUPS, ours beside parasail's
# (Debian libparasail-dev) on the same sequences. Without parasail the
# comparison is left out and the bench says so.
find_path(PARASAIL_INCLUDE_DIR parasail.h)
find_library(PARASAIL_LIBRARY parasail)
grounded_add_bench(bench_align SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/align_bench.cc LIBS grounded_sequence)
if(PARASAIL_INCLUDE_DIR AND PARASAIL_LIBRARY)
  target_include_directories(bench_align PRIVATE ${PARASAIL_INCLUDE_DIR})
  target_link_libraries(bench_align PRIVATE ${PARASAIL_LIBRARY})
  target_compile_definitions(bench_align PRIVATE GROUNDED_HAVE_PARASAIL=1)
endif()
