grounded_algorithm_library(FAMILY audio DEPS Eigen3::Eigen PkgConfig::FFTW3 PkgConfig::SNDFILE)
