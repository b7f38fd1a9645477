# Every dependency comes from Debian 12 (scripts/setup installs them).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3 fftw3f)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
# Orocos KDL (liborocos-kdl-dev): the HAL's inverse kinematics. Debian ships both a CMake config
# (orocos_kdl_LIBRARIES is a bare library name there, no imported target) and pkg-config files;
# pkg-config gives an imported target like the other C libraries above.
pkg_check_modules(OROCOS_KDL REQUIRED IMPORTED_TARGET orocos-kdl>=1.4)

# Debian splits OpenCV into per-module -dev packages; only libopencv-dev (which
# pulls in every module and GUI toolkit) ships OpenCVConfig.cmake. We depend on
# four modules, so locate them directly.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc imgcodecs video)
  find_library(OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  if(NOT TARGET grounded_opencv_${module})
    add_library(grounded_opencv_${module} INTERFACE IMPORTED GLOBAL)
    set_target_properties(grounded_opencv_${module} PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${OPENCV_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES "${OPENCV_${module}_LIBRARY}")
  endif()
endforeach()

find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
if(NOT TARGET grounded_metis)
  add_library(grounded_metis INTERFACE IMPORTED GLOBAL)
  set_target_properties(grounded_metis PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${METIS_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${METIS_LIBRARY}")
endif()

if(GROUNDED_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(GROUNDED_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
