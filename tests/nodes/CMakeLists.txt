# One folder per node family, mirroring nodes/.
grounded_subdirectories()
