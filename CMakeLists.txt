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
option(PAPILIO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PAPILIO_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

# Every papilio target gets the same warnings and the same floating-point
# contract, so results do not depend on whether the compiler fuses a*b+c.
add_library(papilio_options INTERFACE)
target_compile_options(papilio_options INTERFACE
  -Wall -Wextra -Wpedantic -ffp-contract=off
  $<$<BOOL:${PAPILIO_WERROR}>:-Werror>)
target_include_directories(papilio_options INTERFACE ${PROJECT_SOURCE_DIR}/src)
if(PAPILIO_SANITIZE)
  # Any report fails the run: UBSan does not recover, ASan stops at the first error.
  set(papilio_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # GCC 12's -Wmaybe-uninitialized misfires on ASan-instrumented std::regex and std::function.
  target_compile_options(papilio_options INTERFACE ${papilio_sanitizers}
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(papilio_options INTERFACE ${papilio_sanitizers})
endif()
if(PAPILIO_FUZZ)
  # Coverage for libFuzzer in all of papilio's code; the fuzzer's main only in the targets.
  target_compile_options(papilio_options INTERFACE -fsanitize=fuzzer-no-link)
endif()

set(PAPILIO_SOURCE_DIR ${PROJECT_SOURCE_DIR})
add_subdirectory(src)

if(PAPILIO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
