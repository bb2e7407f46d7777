# The one PNG encoder (stb_image_write with libdeflate) and image decoding (stb_image).
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
add_library(papilio_io_image STATIC png_encoder.cpp image_decode.cpp)
target_link_libraries(papilio_io_image PUBLIC papilio_base papilio_options
  PRIVATE PkgConfig::LIBDEFLATE)
