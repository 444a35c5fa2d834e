cmake_minimum_required(VERSION 3.22)
project(rotviz VERSION 0.1.0 DESCRIPTION "Pictures of 3D rotations" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ROTVIZ_BUILD_TESTS "Build the test suite" ON)
option(ROTVIZ_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" OFF)
option(ROTVIZ_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROTVIZ_WERROR "Treat warnings as errors" OFF)
option(ROTVIZ_FUZZ "Build the libFuzzer targets in fuzz/ (clang; ASan + UBSan)" OFF)
# The Python package (src/python, pybind11): not under libFuzzer. Under the sanitizers its tests
# load their runtime into the interpreter first (tests/CMakeLists.txt).
if(ROTVIZ_FUZZ)
  set(python_default OFF)
else()
  set(python_default ON)
endif()
option(ROTVIZ_BUILD_PYTHON "Build the Python package rotviz (needs pybind11 and Python 3)"
       ${python_default})

option(ROTVIZ_CCACHE "Compile through ccache where it is installed (its cache outside the tree)" ON)

# A compiler cache kept across builds and clones (ccache's own folder, ~/.cache/ccache): paths
# under the source tree are hashed relative to it, so another clone of the same sources hits.
if(ROTVIZ_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(ROTVIZ_CCACHE_PROGRAM ccache)
  if(ROTVIZ_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
                                    CCACHE_NOHASHDIR=true ${ROTVIZ_CCACHE_PROGRAM})
  endif()
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# One place for warnings; every target links it PRIVATE.
add_library(rotviz_warnings INTERFACE)
target_compile_options(rotviz_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                 -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s string concatenation at -O3.
  # Eigen's SVD trips its -Wmaybe-uninitialized heuristics the same way.
  target_compile_options(rotviz_warnings INTERFACE -Wno-restrict -Wno-maybe-uninitialized)
endif()
if(ROTVIZ_WERROR)
  target_compile_options(rotviz_warnings INTERFACE -Werror)
endif()

# The libraries are linked into the Python module as well as the program: position-independent,
# with calls inside a library still inlined (no symbol interposition: -fPIC alone would forbid it).
if(ROTVIZ_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-fno-semantic-interposition)
  endif()
endif()

if(ROTVIZ_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(ROTVIZ_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROTVIZ_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Eigen 3.4 or later. Eigen's version file accepts only its own major version (3.4 refuses a
# request for 5, Eigen 5 on Debian 14 one for 3.4), so the least version is checked here.
find_package(Eigen3 REQUIRED NO_MODULE)
if(Eigen3_VERSION VERSION_LESS 3.4)
  message(FATAL_ERROR "rotviz needs Eigen 3.4 or later; found ${Eigen3_VERSION}")
endif()
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

include(GNUInstallDirs)
include(cmake/RotvizLibrary.cmake)
# What `cmake --install` installs falls in three components, the Debian packages of
# scripts/package.sh (cmake/Packaging.cmake): the program, the Python package, and the rest (the
# libraries, their headers and the CMake package) for development.
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME dev)

add_subdirectory(src/base)
add_subdirectory(src/image)
add_subdirectory(src/core)
add_subdirectory(src/scene)
add_subdirectory(src/render)
add_subdirectory(src/pipeline)
add_subdirectory(src/cli)
if(ROTVIZ_BUILD_PYTHON)
  # Debian's own interpreter, whose python3-numpy and python3-pytest setup.sh installs (another
  # python3 may come first on PATH).
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  add_subdirectory(src/python)
endif()
include(cmake/RotvizImageTest.cmake)

if(ROTVIZ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROTVIZ_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ROTVIZ_FUZZ)
  add_subdirectory(fuzz)
endif()

# Installed CMake package: find_package(rotviz) gives rotviz::core, ::scene, ::image, ::render,
# the rotviz::rotviz executable and rotviz_add_image_test().
include(CMakePackageConfigHelpers)
install(EXPORT rotvizTargets NAMESPACE rotviz:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotviz)
configure_package_config_file(cmake/rotvizConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/rotvizConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotviz)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rotvizConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rotvizConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/rotvizConfigVersion.cmake
              cmake/RotvizImageTest.cmake cmake/RotvizImageTestRun.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotviz)

include(cmake/Packaging.cmake)
