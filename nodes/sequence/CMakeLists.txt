grounded_algorithm_library(FAMILY sequence DEPS Eigen3::Eigen Threads::Threads grounded_numeric)
