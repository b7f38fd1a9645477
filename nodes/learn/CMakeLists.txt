grounded_algorithm_library(FAMILY learn DEPS Eigen3::Eigen grounded_numeric)
