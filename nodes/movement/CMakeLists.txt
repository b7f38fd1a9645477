grounded_algorithm_library(FAMILY movement DEPS Eigen3::Eigen)
