# What every layer shares and belongs to none of them: the input error, the
# Image type, the sRGB transfer functions. Header-only.
add_library(papilio_base INTERFACE)
target_sources(papilio_base INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/input_error.h
  ${CMAKE_CURRENT_SOURCE_DIR}/environment_error.h
  ${CMAKE_CURRENT_SOURCE_DIR}/stop_request.h
  ${CMAKE_CURRENT_SOURCE_DIR}/image.h
  ${CMAKE_CURRENT_SOURCE_DIR}/image_average.h
  ${CMAKE_CURRENT_SOURCE_DIR}/number_text.h
  ${CMAKE_CURRENT_SOURCE_DIR}/progress_callback.h
  ${CMAKE_CURRENT_SOURCE_DIR}/srgb.h)
target_link_libraries(papilio_base INTERFACE papilio_options)
