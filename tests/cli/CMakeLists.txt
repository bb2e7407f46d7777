file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
papilio_add_test(papilio_cli_tests SOURCES ${cli_tests} LIBS papilio_cli_lib)
# The tests run the real binary.
add_dependencies(papilio_cli_tests papilio)
