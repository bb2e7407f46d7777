# papilio_clip: a scene's clip, ready to draw or export. Assembles the layers
# (the model, the flight or flock, the bake, the cameras) in one sequence for
# `render` and `export` alike, and renders a clip to frames or a video.
file(GLOB clip_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(papilio_clip STATIC ${clip_sources})
target_link_libraries(papilio_clip PUBLIC papilio_render papilio_io_scene papilio_io_frames
  papilio_io_video papilio_io_exr papilio_io_model papilio_io_export papilio_io_controls papilio_io_cache
  papilio_io_guide papilio_io_wind papilio_io_file papilio_plan papilio_scene papilio_anim
  papilio_world papilio_physics papilio_options)
target_compile_definitions(papilio_clip PRIVATE
  PAPILIO_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/assets/butterfly.glb"
  PAPILIO_VERSION="${PROJECT_VERSION}")
