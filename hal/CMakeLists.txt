# Placeholder until the HAL lands (issue 6).
add_library(grounded_hal INTERFACE)
add_library(grounded::hal ALIAS grounded_hal)
