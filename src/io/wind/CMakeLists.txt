# Wind time series (MODEL.md §8 "Wind"): a CSV of timed air velocities.
add_library(papilio_io_wind STATIC wind_file.cpp)
target_link_libraries(papilio_io_wind PUBLIC papilio_physics papilio_io_file papilio_base papilio_options)
