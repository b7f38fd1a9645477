# Wall time of one chapter-5 trial through hal::Session on the sim and wam:emulated bindings (issue 8).
grounded_add_bench(bench_hal_session SOURCES hal_session_bench.cc LIBS grounded_hal)
# The images of a trial from the session's worker processes to the session: shared memory against the pipe.
grounded_add_bench(bench_unit_transport SOURCES unit_transport_bench.cc LIBS grounded_hal)
