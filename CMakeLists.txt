# flexstress: dynamic stress in flexible multibody systems by the mode-acceleration method.
cmake_minimum_required(VERSION 3.22)
project(flexstress VERSION 0.2.0 LANGUAGES C CXX)  # C is needed by FindHDF5's C component

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

option(FLEXSTRESS_NAN_INIT "Fill Eigen matrices with NaN on construction (debug aid)" OFF)
option(FLEXSTRESS_BUILD_TESTS "Build the test suite" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS ida nvecserial sunmatrixdense sunlinsoldense)
find_package(CHOLMOD REQUIRED)
set(HDF5_PREFER_PARALLEL OFF)
find_package(HDF5 1.10 REQUIRED COMPONENTS C)
if(HDF5_IS_PARALLEL)
  message(FATAL_ERROR "Picked up parallel HDF5 (${HDF5_C_LIBRARIES}); flexstress needs the serial one")
endif()
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(toml11 3.7 REQUIRED CONFIG)
find_package(Spectra 1.0 REQUIRED CONFIG)  # sparse shift-invert Lanczos for the modes of large models
find_package(OpenMP REQUIRED)  # GCC's: element loops on all cores (fem/element_batches.h)

add_compile_options(-Wall -Wextra -Wpedantic)
if(FLEXSTRESS_NAN_INIT)
  add_compile_definitions(EIGEN_INITIALIZE_MATRICES_BY_NAN)
endif()
add_compile_definitions(FLEXSTRESS_VERSION="${PROJECT_VERSION}")

add_subdirectory(common)
add_subdirectory(fem)
add_subdirectory(fea)
add_subdirectory(sim)
add_subdirectory(recover)
add_subdirectory(pipelines/beam)

if(FLEXSTRESS_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_subdirectory(tests)
endif()
