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
option(EVOBALL_TSAN "Build with ThreadSanitizer" OFF)
if(EVOBALL_SANITIZE AND EVOBALL_TSAN)
  message(FATAL_ERROR "EVOBALL_SANITIZE and EVOBALL_TSAN exclude each other")
endif()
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
add_subdirectory(src/config)
add_subdirectory(src/io)
add_subdirectory(src/app)
add_subdirectory(src/report)
add_subdirectory(src/dist)
# benchmark and test scaffolding (not a product layer); the cli's `evoball bench` links it.
add_subdirectory(bench/support)
add_subdirectory(src/cli)

# the Python module (src/python, docs/python.md): on by default when pybind11 and Python are found.
option(EVOBALL_WITH_PYTHON "Build the Python module evoball (needs pybind11-dev, python3-dev)" ON)
set(EVOBALL_PYTHON_BUILT OFF)
if(EVOBALL_WITH_PYTHON AND EVOBALL_SANITIZE)
  message(STATUS "evoball: Python module not built: a sanitizer build cannot be loaded by python3")
elseif(EVOBALL_WITH_PYTHON)
  # the system interpreter (where Debian's numpy and pytest are), not one earlier on PATH
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)  # uses the Python3 found here
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(EVOBALL_PYTHON_INSTALL_DIR
        "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
        CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")
    message(STATUS "evoball: Python module on (Python ${Python3_VERSION}, pybind11 "
                   "${pybind11_VERSION}): PYTHONPATH=${PROJECT_BINARY_DIR}/python")
    add_subdirectory(src/python)
    set(EVOBALL_PYTHON_BUILT ON)
  else()
    message(STATUS "evoball: Python module not built: pybind11 or the Python headers are missing "
                   "(apt-get install pybind11-dev python3-dev python3-numpy, or "
                   "-DEVOBALL_WITH_PYTHON=OFF to silence this)")
  endif()
endif()

if(EVOBALL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(EVOBALL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
