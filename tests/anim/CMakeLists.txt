file(GLOB anim_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(anim_tests)
  papilio_add_test(papilio_anim_tests SOURCES ${anim_tests} LIBS papilio_anim)
endif()
