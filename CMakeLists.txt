cmake_minimum_required(VERSION 3.25)
# C is enabled because FindHDF5 probes the HDF5 C library through the C compiler.
project(greenpack VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GREENPACK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GREENPACK_BUILD_BENCH "Build the Google Benchmark programs" ON)

# Python: Debian's interpreter (the one with python3-numpy, python3-h5py and python3-pytest)
# rather than whatever python3 comes first on PATH (often a pyenv shim without them);
# -DPython3_EXECUTABLE=... picks another. The module and the pytest suite use the same one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the module and its tests")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_Development.Module_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_Development.Module_FOUND AND pybind11_FOUND)
  set(greenpack_python_default ON)
else()
  set(greenpack_python_default OFF)
endif()
option(GREENPACK_BUILD_PYTHON "Build the Python module greenpack (pybind11; on when Python and pybind11 are found)"
       ${greenpack_python_default})

add_compile_options(-Wall -Wextra -Wpedantic)
# Same bits on every x86-64 machine (determinism is a product promise, docs/ARCHITECTURE.md):
# a * b + c is never contracted into an FMA (-ffp-contract=off, an interface option of
# greenpack_core, kernels/CMakeLists.txt), so the instruction set changes the speed of the
# vector kernels (kernels/core/lanes.hpp), never their results. x86-64-v2 (SSE4.2) is the floor
# (std::rint and std::floor in one instruction); GREENPACK_ISA picks wider vectors (docs/performance.md).
set(GREENPACK_ISA "auto" CACHE STRING
    "x86-64 level: x86-64-v2 (SSE4.2), x86-64-v3 (AVX2), x86-64-v4 (AVX-512), or auto (v3 where this machine runs it, else v2)")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(GREENPACK_ISA STREQUAL "auto")
    include(cmake/DetectIsa.cmake)
    greenpack_detect_isa(GREENPACK_ISA_USED)
  else()
    set(GREENPACK_ISA_USED ${GREENPACK_ISA})
  endif()
  message(STATUS "greenpack: -march=${GREENPACK_ISA_USED}")
  # A build-tree interface option of greenpack_core beside -ffp-contract=off (kernels/CMakeLists.txt):
  # this build's targets get it, an installed package's users choose their own.
  set(GREENPACK_ARCH_OPTIONS -march=${GREENPACK_ISA_USED})
endif()

find_package(TBB REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
# Ensembles over MPI ranks (docs/scaling.md); without it, or not launched by mpirun, one process.
find_package(MPI COMPONENTS C QUIET)
option(GREENPACK_WITH_MPI "Spread `greenpack run` over MPI ranks (OpenMPI)" ${MPI_C_FOUND})
if(GREENPACK_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
endif()

include(GNUInstallDirs)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/pipeline/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/greenpack/version.hpp @ONLY)

# The extension links the static libraries into a shared object: they must be position
# independent (it changes addressing, not arithmetic: the same bits). Tests and benchmarks
# need not be.
if(GREENPACK_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
add_subdirectory(kernels)
add_subdirectory(render)
add_subdirectory(pipeline)
if(GREENPACK_BUILD_PYTHON)
  add_subdirectory(python)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE OFF)

# The package for C++ users: `cmake --install` puts the kernel layers' libraries and headers
# under the prefix with a package config, so that find_package(greenpack) gives
# greenpack::kernels (all layers) and greenpack::<layer> (docs/ARCHITECTURE.md, "Using the
# kernels from another project"); the ctest install.downstream builds a small project against it.
include(CMakePackageConfigHelpers)
set(GREENPACK_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/greenpack)
install(EXPORT greenpack-targets NAMESPACE greenpack:: FILE greenpackTargets.cmake DESTINATION ${GREENPACK_CMAKE_DIR})
configure_package_config_file(cmake/greenpackConfig.cmake.in ${PROJECT_BINARY_DIR}/greenpackConfig.cmake
                              INSTALL_DESTINATION ${GREENPACK_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/greenpackConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/greenpackConfig.cmake ${PROJECT_BINARY_DIR}/greenpackConfigVersion.cmake
        DESTINATION ${GREENPACK_CMAKE_DIR})

if(GREENPACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GREENPACK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
