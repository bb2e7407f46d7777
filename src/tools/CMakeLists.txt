# Tools that make the committed assets (DESIGN.md: the asset's provenance is code).
add_library(papilio_butterfly_asset STATIC
  wing_pattern.cpp wing_texture.cpp butterfly_mesh.cpp butterfly_model.cpp)
target_link_libraries(papilio_butterfly_asset PUBLIC papilio_scene papilio_options)

add_executable(make_butterfly make_butterfly.cpp)
target_link_libraries(make_butterfly PRIVATE papilio_butterfly_asset papilio_io_export papilio_options)

add_library(papilio_garden_asset STATIC garden_model.cpp)
target_link_libraries(papilio_garden_asset PUBLIC papilio_scene papilio_options)

add_executable(make_garden make_garden.cpp)
target_link_libraries(make_garden PRIVATE papilio_garden_asset papilio_io_export papilio_options)
