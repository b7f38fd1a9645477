grounded_add_bench(bench_cluster SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cluster_bench.cc LIBS grounded_cluster)
