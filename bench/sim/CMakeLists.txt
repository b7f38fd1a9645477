# Real-time factor of the simulation (issue 5): a chapter-5-like trial, physics alone and with
# the head's cameras on.
grounded_add_bench(bench_sim SOURCES sim_bench.cc LIBS grounded_sim)
