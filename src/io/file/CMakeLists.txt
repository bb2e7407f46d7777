# Atomic writes, output folders, staging folders, file-name helpers, the CSV tables users write.
add_library(papilio_io_file STATIC
  atomic_file.cpp output_folder.cpp staging.cpp file_names.cpp text_file.cpp csv_table.cpp
  timed_rows.cpp child_process.cpp output_file.cpp output_format.cpp)
target_link_libraries(papilio_io_file PUBLIC papilio_base papilio_options)
