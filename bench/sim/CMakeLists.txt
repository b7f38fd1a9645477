# Real-time factor of the simulation (issue 5): a chapter-5-like trial, physics alone and with
# the head's cameras on; and where a resting step's cost goes (the robot, a block, an object
# upright or flipped). grounded_engine only for thread_cpu_seconds (engine/cpu_time.h).
grounded_add_bench(bench_sim SOURCES sim_bench.cc step_cost_bench.cc LIBS grounded_sim grounded_engine)
