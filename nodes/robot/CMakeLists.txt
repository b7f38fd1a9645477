# The robot nodes (hal.*): engine adapters over the HAL (grounded::hal). No algorithm code of
# their own; the family library only carries the dependency.
grounded_algorithm_library(FAMILY robot DEPS grounded_hal grounded_opencv_core)
