# Placeholder until the simulation library lands (issue 5).
add_library(grounded_sim INTERFACE)
add_library(grounded::sim ALIAS grounded_sim)
