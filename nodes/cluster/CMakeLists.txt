grounded_algorithm_library(FAMILY cluster DEPS Eigen3::Eigen grounded_metis grounded_eval grounded_numeric)
