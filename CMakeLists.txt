cmake_minimum_required(VERSION 3.25)
project(papilio VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PAPILIO_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(PAPILIO_BUILD_TESTS "Build the test suite" ON)
option(PAPILIO_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)

# Every papilio target gets the same warnings and the same floating-point
# contract, so results do not depend on whether the compiler fuses a*b+c.
add_library(papilio_options INTERFACE)
target_compile_options(papilio_options INTERFACE
  -Wall -Wextra -Wpedantic -ffp-contract=off
  $<$<BOOL:${PAPILIO_WERROR}>:-Werror>)
target_include_directories(papilio_options INTERFACE ${PROJECT_SOURCE_DIR}/src)

set(PAPILIO_SOURCE_DIR ${PROJECT_SOURCE_DIR})
add_subdirectory(src)

if(PAPILIO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
