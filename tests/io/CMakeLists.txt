file(GLOB io_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(io_tests)
  papilio_add_test(papilio_io_tests SOURCES ${io_tests} LIBS papilio_io)
endif()
