file(GLOB physics_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(physics_tests)
  papilio_add_test(papilio_physics_tests SOURCES ${physics_tests} LIBS papilio_physics)
endif()
