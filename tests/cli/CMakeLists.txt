papilio_add_test_folder(papilio_cli LIBS papilio_cli_lib PkgConfig::LIBAV PkgConfig::OPENEXR)
# The tests run the real binary.
add_dependencies(papilio_cli_tests papilio)
add_dependencies(papilio_cli_gltests papilio)
