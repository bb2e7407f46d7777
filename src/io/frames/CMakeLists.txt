# Frame output: the encode pool, output patterns, per-frame and clip sidecars.
find_package(nlohmann_json REQUIRED)
add_library(papilio_io_frames STATIC frame_writer.cpp frame_pattern.cpp frame_sidecar.cpp
  frame_claims.cpp)
target_link_libraries(papilio_io_frames
  PUBLIC papilio_io_file papilio_io_image papilio_scene papilio_anim nlohmann_json::nlohmann_json
         papilio_options
  PRIVATE Threads::Threads)
