cmake_minimum_required(VERSION 3.18)  # find_library(... REQUIRED)
project(elbench VERSION 0.2.0 LANGUAGES CXX)

# Release by default: elbench exists to run many studies fast.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_TESTING "Build the Catch2 test suite" ON)
option(ELBENCH_BUILD_BENCHMARKS "Build the Google Benchmark timings in bench/" OFF)
option(ELBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets (clang only; scripts/fuzz configures build-fuzz/ with clang-14).
option(ELBENCH_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED COMPONENTS program_options)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Threads REQUIRED)
# CVODE for the stiff integrator cvode_bdf (Debian libsundials-dev).
find_package(SUNDIALS 6.4 REQUIRED)
# NLopt's derivative-free optimizers for elbench tune (Debian libnlopt-cxx-dev).
find_package(NLopt 2.7 REQUIRED)
# SLEEF's vectorised sincos for the two-link arm (Debian libsleef-dev; no CMake package).
find_path(SLEEF_INCLUDE_DIR sleef.h PATH_SUFFIXES ${CMAKE_LIBRARY_ARCHITECTURE} REQUIRED)
find_library(SLEEF_LIBRARY sleef REQUIRED)
# URDF robots: urdfdom parses, Orocos KDL computes (Debian liborocos-kdl-dev,
# libkdl-parser-dev, liburdfdom-dev). Their CMake files are catkin's or set
# variables only, so the libraries are found directly.
find_path(KDL_INCLUDE_DIR kdl/chain.hpp REQUIRED)
find_library(KDL_LIBRARY orocos-kdl REQUIRED)
find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
find_path(URDFDOM_INCLUDE_DIR urdf_parser/urdf_parser.h REQUIRED)
find_library(URDFDOM_MODEL_LIBRARY urdfdom_model REQUIRED)
find_library(CONSOLE_BRIDGE_LIBRARY console_bridge REQUIRED)  # urdfdom's messages
# MJCF robots: MuJoCo 2.2 reads and compiles them (libmujoco-dev), TinyXML2
# lists the files a model names before MuJoCo sees it (libtinyxml2-dev).
# Debian's MuJoCo CMake package names /usr/include/libqhull_r/ (absent
# without libqhull-dev), so the library is found directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_package(tinyxml2 REQUIRED)

# Warnings live in one INTERFACE target that every target links.
add_library(elbench_warnings INTERFACE)
target_compile_options(elbench_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)

if(ELBENCH_FUZZ)
  # Coverage instrumentation for the library too, so libFuzzer sees its branches.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(ELBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 reports false maybe-uninitialized warnings inside libstdc++'s
  # <regex> (pulled in by Catch2) when instrumenting; the Release build keeps it.
  # (scripts/setup builds this with clang-14, which has no such warning.)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

include(GNUInstallDirs)
add_subdirectory(lib)
add_subdirectory(apps/elbench)

# cmake --install build --prefix P: headers, elbench::core and elbench::cli,
# the elbench executable and a CMake package, find_package(elbench CONFIG)
# (docs/api.md says what of it is public).
include(CMakePackageConfigHelpers)
set(ELBENCH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/elbench)
install(TARGETS elbench_core elbench_cli elbench_plugin_api EXPORT elbenchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS elbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY lib/elbench apps/elbench/include/elbench DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/lib/generated/elbench/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/elbench)
install(EXPORT elbenchTargets NAMESPACE elbench:: DESTINATION ${ELBENCH_CMAKE_DIR})
configure_package_config_file(cmake/elbenchConfig.cmake.in ${PROJECT_BINARY_DIR}/elbenchConfig.cmake
                              INSTALL_DESTINATION ${ELBENCH_CMAKE_DIR})
# 0.x: a minor version may change the API (docs/api.md), so only the same minor matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/elbenchConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/elbenchConfig.cmake ${PROJECT_BINARY_DIR}/elbenchConfigVersion.cmake
        DESTINATION ${ELBENCH_CMAKE_DIR})

# The Python module (python/): the system python3, which has Debian's numpy.
# Not in the sanitizer and fuzz builds: python3 itself is not instrumented,
# and an instrumented module cannot be loaded into it.
if(ELBENCH_SANITIZE OR ELBENCH_FUZZ)
  set(python_default OFF)
else()
  set(python_default ON)
endif()
option(ELBENCH_BUILD_PYTHON "Build the Python module (pybind11)" ${python_default})
if(ELBENCH_BUILD_PYTHON)
  if(EXISTS /usr/bin/python3 AND NOT PYTHON_EXECUTABLE)
    set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
  endif()
  add_subdirectory(python)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(test)
endif()
if(ELBENCH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(ELBENCH_FUZZ)
  add_subdirectory(fuzz)
endif()
