file(GLOB physics_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(papilio_physics STATIC ${physics_sources})
find_package(Threads REQUIRED)
target_link_libraries(papilio_physics PUBLIC papilio_base papilio_options Threads::Threads)
