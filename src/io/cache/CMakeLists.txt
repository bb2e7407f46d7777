# The flight cache file (docs/farm.md): a clip's baked cast, read back bit for bit.
add_library(papilio_io_cache STATIC flight_cache.cpp)
target_link_libraries(papilio_io_cache PUBLIC papilio_anim papilio_io_file papilio_base papilio_options)
