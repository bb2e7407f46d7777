find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
include(GoogleTest)

# What every test target is compiled with, so all can share one precompiled
# header. GCC refuses it where a flag or macro differs, and OpenEXR's flags
# bring -pthread (which defines _REENTRANT) to the tests that link it: every
# test is compiled with -pthread.
function(papilio_test_compile_settings name)
  target_link_libraries(${name} PRIVATE papilio_options GTest::gtest Threads::Threads)
  target_compile_options(${name} PRIVATE -pthread)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_compile_definitions(${name} PRIVATE
    PAPILIO_SOURCE_DIR="${PAPILIO_SOURCE_DIR}"
    PAPILIO_BINARY_DIR="${PROJECT_BINARY_DIR}")
endfunction()

# gtest and the standard headers every test file takes cost about 3 s of
# parsing a file on this 2-core machine (more under ASan): parsed once here,
# for all 120 test files (docs/testing.md "Build time").
add_library(papilio_test_pch OBJECT pch_anchor.cpp)
papilio_test_compile_settings(papilio_test_pch)
target_precompile_headers(papilio_test_pch PRIVATE
  <gtest/gtest.h> <algorithm> <cmath> <cstdint> <filesystem> <fstream> <functional> <map>
  <memory> <optional> <sstream> <string> <string_view> <vector> <nlohmann/json.hpp>)

# papilio_add_test(NAME SOURCES... LIBS ... [LABELS ...])
function(papilio_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  papilio_test_compile_settings(${name})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_precompile_headers(${name} REUSE_FROM papilio_test_pch)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

# papilio_add_test_folder(PREFIX [SOURCES helpers...] LIBS ... [SUBFOLDERS dirs...]):
# every *_test.cpp of the calling folder in PREFIX_tests, every *_gltest.cpp (a
# live GL context, Magnum's *GLTest convention) in PREFIX_gltests with the gl
# label, so a new test file always builds and `ctest -L gl` selects the GL ones.
# SOURCES (test helpers, not tests) go into both. SUBFOLDERS' tests join them:
# tests of a library grouped in folders as its sources are.
function(papilio_add_test_folder prefix)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;SUBFOLDERS" ${ARGN})
  set(folders ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(sub IN LISTS T_SUBFOLDERS)
    list(APPEND folders ${CMAKE_CURRENT_SOURCE_DIR}/${sub})
  endforeach()
  list(TRANSFORM folders APPEND /*_test.cpp OUTPUT_VARIABLE cpu_globs)
  list(TRANSFORM folders APPEND /*_gltest.cpp OUTPUT_VARIABLE gl_globs)
  file(GLOB cpu_tests CONFIGURE_DEPENDS ${cpu_globs})
  file(GLOB gl_tests CONFIGURE_DEPENDS ${gl_globs})
  if(cpu_tests)
    papilio_add_test(${prefix}_tests SOURCES ${cpu_tests} ${T_SOURCES} LIBS ${T_LIBS}
                     LABELS ${T_LABELS})
  endif()
  if(gl_tests)
    papilio_add_test(${prefix}_gltests SOURCES ${gl_tests} ${T_SOURCES} LIBS ${T_LIBS}
                     LABELS gl ${T_LABELS})
  endif()
endfunction()

foreach(layer base physics world plan anim scene io render clip cli tools golden export farm fuzz bench)
  add_subdirectory(${layer})
endforeach()

# The set-up script's npm lookup, on fake machines (cmake/find_npm.sh).
add_test(NAME SetupFindNpm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setup/find_npm_test.sh)
