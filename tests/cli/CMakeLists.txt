papilio_add_test_folder(papilio_cli LIBS papilio_cli_lib PkgConfig::LIBAV PkgConfig::OPENEXR)
# The tests run the real binary.
add_dependencies(papilio_cli_tests papilio)
add_dependencies(papilio_cli_gltests papilio)
# docs/reproduction.md's figures (Fig. 3, Fig. 4, drawn by gnuplot) remade into the build tree.
add_test(NAME Figures.MakeFiguresRemakesFig3AndFig4
         COMMAND bash ${PAPILIO_SOURCE_DIR}/docs/figures/make_figures.sh $<TARGET_FILE:papilio>
                 ${PROJECT_BINARY_DIR}/test_scratch/figures)
set_tests_properties(Figures.MakeFiguresRemakesFig3AndFig4 PROPERTIES
  PASS_REGULAR_EXPRESSION "wrote 2 figures")
