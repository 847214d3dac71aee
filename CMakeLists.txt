cmake_minimum_required(VERSION 3.25)
project(servowalk VERSION 0.1.0 LANGUAGES C CXX ASM)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SERVOWALK_NATIVE "Compile for this machine's CPU (-march=native) instead of the compiler's default target" OFF)
option(SERVOWALK_BUILD_TESTS "Build the tests" ON)
option(SERVOWALK_BUILD_BENCH "Build the benchmarks" ON)
option(SERVOWALK_BUILD_EXAMPLES "Build examples/ in the tree" ON)
option(SERVOWALK_BUILD_PYTHON "Build the Python package (pybind11)" ON)
option(SERVOWALK_BUILD_VIEWER "Bundle the replay viewer (viewer/, Node.js and its npm packages) into `servowalk view`" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports Eigen's vectorised fixed-size code as out of bounds or uninitialised with
# AVX-512 (GCC bug 106247, Eigen issue 2506), and std::string concatenation as overlapping
# memcpy (GCC bug 105329): false positives that would drown real warnings.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-array-bounds -Wno-maybe-uninitialized -Wno-restrict)
endif()
if(SERVOWALK_NATIVE)
  add_compile_options(-march=native)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(Qhull REQUIRED)
find_package(assimp REQUIRED)
find_package(mujoco REQUIRED)
if(SERVOWALK_BUILD_PYTHON)
  # The layers' static libraries go into the extension module, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG REQUIRED)
  # Where the installed package goes: the interpreter's own directory for locally installed
  # packages (Debian's python3: /usr/local/lib/python3.X/dist-packages).
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                  OUTPUT_VARIABLE python_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(SERVOWALK_PYTHON_INSTALL_DIR "${python_platlib}" CACHE PATH
      "Directory the Python package `servowalk` is installed into (component python)")
endif()

# Where the shipped robots and scenarios live, for tests and the command line defaults.
set(SERVOWALK_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

include(GNUInstallDirs)
add_subdirectory(src)
include(cmake/install.cmake)

if(SERVOWALK_BUILD_EXAMPLES)
  # examples/ is a standalone project built here against the tree's targets, as a user builds
  # it against the installed package.
  set(servowalk_ROBOTS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/robots")
  add_subdirectory(examples)
endif()

if(SERVOWALK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(SERVOWALK_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
