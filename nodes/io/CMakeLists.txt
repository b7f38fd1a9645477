grounded_algorithm_library(FAMILY io DEPS grounded_data)
