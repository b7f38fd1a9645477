# Checks of numeric input shared by the algorithm libraries (cluster, learn, sequence).
grounded_algorithm_library(FAMILY numeric DEPS Eigen3::Eigen)
