cmake_minimum_required(VERSION 3.20)
project(poise VERSION 0.2.0 LANGUAGES C CXX)

# The version lives in two places that must agree: project() here and the macros in poise.h.
# The SONAME's version: the major, and before 1.0 the minor too (a 0.x minor changes the ABI).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(POISE_ABI_MAJOR 0.${PROJECT_VERSION_MINOR})
else()
  set(POISE_ABI_MAJOR ${PROJECT_VERSION_MAJOR})
endif()
file(STRINGS ${PROJECT_SOURCE_DIR}/capi/include/poise.h _poise_version_lines
     REGEX "^#define POISE_VERSION_(MAJOR|MINOR|PATCH) ")
string(REGEX REPLACE ".*MAJOR ([0-9]+).*MINOR ([0-9]+).*PATCH ([0-9]+).*" "\\1.\\2.\\3"
       _poise_header_version "${_poise_version_lines}")
if(NOT _poise_header_version VERSION_EQUAL PROJECT_VERSION)
  message(FATAL_ERROR "poise.h says ${_poise_header_version}, CMakeLists.txt says ${PROJECT_VERSION}")
endif()

option(POISE_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(POISE_BUILD_TESTS "Build the test suite" ON)
option(POISE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POISE_FUZZ "Build the libFuzzer import harness (clang only; tools/fuzz.sh)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
# Static parts are linked into the shared libpoise, so everything is position independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in build/bin, libraries in build/lib.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra)
if(POISE_WERROR)
  add_compile_options(-Werror)
endif()
if(POISE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "POISE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Our code instrumented for coverage and checked by ASan/UBSan; assimp is not instrumented.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(POISE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp 5 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# Bullet's own CMake config is broken on Debian (it lists BulletInverseDynamics, which only
# libbullet-extras-dev has, so linking fails); its double-precision
# build, whose pkg-config flags carry BT_USE_DOUBLE_PRECISION (docs/ragdoll.md).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)

add_subdirectory(sdk)
add_subdirectory(importers)
add_subdirectory(capi)
add_subdirectory(tools)
add_subdirectory(samples)

if(POISE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POISE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
