grounded_algorithm_library(FAMILY eval DEPS Eigen3::Eigen)
