cmake_minimum_required(VERSION 3.25)
project(bics VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Boundary-integral Stokes solver for deformable cells between walls")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BICS_BUILD_TESTS "Build the Catch2 test suite" ON)
option(BICS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(BICS_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

# ---- dependencies (all Debian 12 packages, see scripts/setup.sh) ------------------
find_package(PkgConfig REQUIRED)
# PETSc's .pc carries no -std flag in Debian's build, but never let one leak in.
pkg_search_module(PETSC REQUIRED IMPORTED_TARGET PETSc)
pkg_search_module(FFTW REQUIRED IMPORTED_TARGET fftw3)
pkg_search_module(HDF5 REQUIRED IMPORTED_TARGET hdf5-openmpi)   # parallel flavour
pkg_search_module(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)  # summary.json
find_package(CLI11 2.1 REQUIRED)           # the command line
if(BICS_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
endif()
if(BICS_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(NOT benchmark_FOUND)
    pkg_search_module(BENCHMARK IMPORTED_TARGET benchmark)
  endif()
endif()

# ---- common flags -------------------------------------------------------------------
add_library(bics_warnings INTERFACE)
target_compile_options(bics_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)
if(BICS_SANITIZE)
  target_compile_options(bics_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(bics_warnings INTERFACE -fsanitize=address,undefined)
endif()

configure_file(include/bics/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/bics/version.hpp @ONLY)

# ---- library: one module per folder, dependencies one-way (docs/architecture.md) ---
add_library(bics_core
  src/util/error.cpp
  src/util/petsc_env.cpp
  src/util/log.cpp
  src/util/mpi.cpp
  src/util/hdf5.cpp
  src/sh/legendre.cpp
  src/sh/grid.cpp
  src/sh/coeffs.cpp
  src/sh/transform.cpp
  src/sh/rotation.cpp
  src/surface/surface.cpp
  src/surface/shapes.cpp
  src/surface/closest_point.cpp
  src/membrane/laws.cpp
  src/membrane/membrane.cpp
  src/membrane/shen2018.cpp
  src/kernels/free_space.cpp
  src/kernels/blake.cpp
  src/kernels/screened.cpp
  src/kernels/two_wall_spectral.cpp
  src/kernels/two_wall_spectral_sum.cpp
  src/kernels/wall_scalars.cpp
  src/kernels/liron_mochon.cpp
  src/kernels/two_wall_exact.cpp
  src/kernels/two_wall_table.cpp
  src/kernels/two_wall_kernel.cpp
  src/kernels/two_wall_periodic.cpp
  src/kernels/two_wall_drag.cpp
  src/quadrature/sources.cpp
  src/quadrature/singular.cpp
  src/quadrature/near.cpp
  src/solver/krylov.cpp
  src/solver/velocity.cpp
  src/solver/terms.cpp
  src/solver/model.cpp
  src/solver/simulation.cpp
  src/solver/semi_implicit.cpp
  src/solver/probe.cpp
  src/diagnostics/relaxation.cpp
  src/diagnostics/stationarity.cpp
  src/diagnostics/shape.cpp
  src/scene/scene.cpp
  src/scene/build.cpp
  src/io/checkpoint.cpp
  src/io/surface_output.cpp
  src/io/run_writer.cpp
  src/studies/pair_study.cpp
)
target_include_directories(bics_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(bics_core PUBLIC Eigen3::Eigen PkgConfig::PETSC PkgConfig::FFTW
                      PkgConfig::HDF5 MPI::MPI_CXX PRIVATE PkgConfig::TOMLPP nlohmann_json::nlohmann_json bics_warnings)
# the pair sums vectorize across sources (include/bics/util/simd.hpp)
target_compile_options(bics_core PRIVATE -fopenmp-simd -fno-math-errno)

# ---- the command line -----------------------------------------------------------------
add_executable(bics apps/main.cpp apps/accuracy.cpp apps/accuracy_surface.cpp apps/accuracy_membrane.cpp
               apps/accuracy_quadrature.cpp apps/accuracy_capsule.cpp apps/accuracy_green.cpp apps/accuracy_drag.cpp apps/accuracy_wall_grid.cpp apps/accuracy_wall_spectral.cpp apps/green.cpp apps/pair.cpp apps/probe.cpp
               apps/check.cpp apps/run.cpp apps/cli.cpp)
target_link_libraries(bics PRIVATE bics_core bics_warnings nlohmann_json::nlohmann_json CLI11::CLI11)
# bics study runs the Python study tool of this source tree (python/bics/study.py)
target_compile_definitions(bics PRIVATE BICS_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python")

if(BICS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BICS_BUILD_BENCHMARKS AND (benchmark_FOUND OR BENCHMARK_FOUND))
  add_subdirectory(bench)
endif()
