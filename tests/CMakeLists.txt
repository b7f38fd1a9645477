grounded_subdirectories()
