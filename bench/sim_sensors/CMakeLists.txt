# Sensor costs of the simulation (issue 5): RGB-D and colour frames from the software
# rasteriser, and the microphone synthesiser's real-time factor.
grounded_add_bench(bench_sim_sensors SOURCES sim_sensors_bench.cc LIBS grounded_sim)
