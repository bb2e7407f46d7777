find_package(assimp REQUIRED)
# The GLB guide is written with assimp's own exporter, as a DCC tool would.
papilio_add_test_folder(papilio_io_guide LIBS papilio_io_guide assimp::assimp)
