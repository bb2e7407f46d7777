file(GLOB scene_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(scene_tests)
  papilio_add_test(papilio_scene_tests SOURCES ${scene_tests} LIBS papilio_scene)
endif()
