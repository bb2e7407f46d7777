file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
papilio_add_test(papilio_cli_tests SOURCES ${cli_tests} LIBS papilio_cli_lib)
# Tests that need a GL context live in *_gltest.cpp and carry the gl label.
file(GLOB cli_gl_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_gltest.cpp)
papilio_add_test(papilio_cli_gltests SOURCES ${cli_gl_tests} LIBS papilio_cli_lib LABELS gl)
# The tests run the real binary.
add_dependencies(papilio_cli_tests papilio)
add_dependencies(papilio_cli_gltests papilio)
