# Video output: H.264 MP4, VP9 WebM and ProRes 4444 MOV through FFmpeg's
# libraries (Debian 12's libavcodec59 carries libx264 and libvpx).
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavcodec libavformat libavutil libswscale)
add_library(papilio_io_video STATIC video_format.cpp video_writer.cpp)
target_link_libraries(papilio_io_video PUBLIC papilio_base papilio_io_file papilio_options
  PRIVATE PkgConfig::LIBAV Threads::Threads)
