# bench_log: record-log append and read throughput (records/s, MB/s) for
# 64-byte and 1 MiB payloads, beside a bare write(2)/pread(2) loop of the same
# bytes and the CRC-32 alone.
grounded_add_bench(bench_log SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/log_bench.cc LIBS grounded_engine)
