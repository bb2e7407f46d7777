# Figures (docs/plots.md): plain-data panels and series, drawn by gnuplot;
# the paper's figures and a planned flight's, made from the model's data.
add_library(papilio_io_plot STATIC gnuplot_writer.cpp figures.cpp)
target_link_libraries(papilio_io_plot PUBLIC papilio_io_file papilio_plan papilio_physics papilio_base
  papilio_options)
