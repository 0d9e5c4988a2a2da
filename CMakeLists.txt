cmake_minimum_required(VERSION 3.25)
project(evoball VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(EVOBALL_WERROR "Treat warnings as errors" OFF)
option(EVOBALL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(EVOBALL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(EVOBALL_BUILD_BENCH "Build the Google Benchmark programs" ON)
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only; the deprecated C++ bindings are not used
find_package(MPI COMPONENTS CXX QUIET)
option(EVOBALL_WITH_MPI "Build the MPI island and sweep runners (needs OpenMPI)" ${MPI_CXX_FOUND})
if(EVOBALL_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "EVOBALL_WITH_MPI is ON but MPI was not found: apt-get install libopenmpi-dev openmpi-bin")
endif()

include(cmake/evoball_options.cmake)
include(cmake/evoball_deps.cmake)

enable_testing()
include(GoogleTest)

# layers, bottom up: each folder defines one library target evoball_<layer>.
add_subdirectory(src/core)
add_subdirectory(src/gp)
add_subdirectory(src/world)
add_subdirectory(src/sim/lut)
add_subdirectory(src/sim/bullet)
add_subdirectory(src/render)
add_subdirectory(src/vision)
add_subdirectory(src/tasks)
add_subdirectory(src/io)
add_subdirectory(src/dist)
# benchmark and test scaffolding (not a product layer); the cli's `evoball bench` links it.
add_subdirectory(bench/support)
add_subdirectory(src/cli)

if(EVOBALL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(EVOBALL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
