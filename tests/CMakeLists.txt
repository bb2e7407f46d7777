find_package(GTest REQUIRED)
include(GoogleTest)

# papilio_add_test(NAME SOURCES... LIBS ... [LABELS ...])
function(papilio_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} papilio_options GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_compile_definitions(${name} PRIVATE
    PAPILIO_SOURCE_DIR="${PAPILIO_SOURCE_DIR}"
    PAPILIO_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

foreach(layer physics anim scene io render cli tools golden export bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

# The set-up script's npm lookup, on fake machines (cmake/find_npm.sh).
add_test(NAME SetupFindNpm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setup/find_npm_test.sh)
