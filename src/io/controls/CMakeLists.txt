# Control schedules (MODEL.md §8): one φ and one bank per half-stroke, as CSV.
add_library(papilio_io_controls STATIC control_file.cpp)
target_link_libraries(papilio_io_controls PUBLIC papilio_physics papilio_io_file papilio_base papilio_options)
