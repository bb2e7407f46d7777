# Figures (README "Plots"): plain-data panels and series, drawn by gnuplot.
add_library(papilio_io_plot STATIC gnuplot_writer.cpp)
target_link_libraries(papilio_io_plot PUBLIC papilio_io_file papilio_base papilio_options)
