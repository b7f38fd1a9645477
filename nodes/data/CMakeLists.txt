grounded_algorithm_library(FAMILY data DEPS Eigen3::Eigen)
