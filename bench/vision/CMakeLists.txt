grounded_add_bench(bench_vision SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tracker_bench.cc ${CMAKE_CURRENT_SOURCE_DIR}/flow_cap_bench.cc LIBS grounded_vision grounded_sim grounded_opencv_imgproc)
